// The six parameter services and /parameter_events of our nodes, used the way `ros2 param`
// uses them, by a client written directly on Fast DDS (ros2_param_client.hpp): a node started
// as its own process, and the nodes inside orchard_nav_container, each under its own name.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "child_process.hpp"
#include "parameter_test_support.hpp"
#include "track_controller_harness.hpp"
#include "yaml-cpp/yaml.h"

namespace orchard_nav::test {
namespace {

TEST_F(ParameterServicesTest, Ros2ParamVerbsOnATrackControllerProcess) {
  RawParticipant participant(lease_.id());
  EventReader events(participant);
  Ros2ParamClient client(participant, "/track_controller");
  ChildProcess node({TRACK_CONTROLLER_PATH}, {});
  ASSERT_TRUE(client.waitForServices(seconds(20))) << "all six parameter services";

  // The start-up event lists every declared parameter with its value.
  const auto startup = events.waitFor(
      "/track_controller", [](const auto& e) { return !e.new_parameters().empty(); }, seconds(10));
  ASSERT_TRUE(startup.has_value()) << "the start-up ParameterEvent";
  const auto& initial = startup->new_parameters();
  const auto v_nom_entry = std::find_if(initial.begin(), initial.end(),
                                        [](const auto& p) { return p.name() == "v_nom"; });
  ASSERT_NE(v_nom_entry, initial.end());
  EXPECT_EQ(v_nom_entry->value().type(), kDouble);
  EXPECT_DOUBLE_EQ(v_nom_entry->value().double_value(), 0.6);

  // list: every parameter, the layer's use_sim_time and start_type_description_service among
  // them, as rclcpp lists them.
  srv::ListParameters_Request list_request;
  list_request.depth(0);
  const auto list = client.list.call(list_request, kCallTimeout);
  ASSERT_TRUE(list.has_value());
  const auto& names = list->result().names();
  for (const char* name : {"use_sim_time", "start_type_description_service", "v_nom", "rate_hz",
                           "mode", "max_waypoints"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  EXPECT_EQ(names.size(), initial.size());

  // get and get_parameter_types.
  const auto v_nom = getOne(client, "v_nom");
  ASSERT_TRUE(v_nom.has_value());
  EXPECT_DOUBLE_EQ(v_nom->double_value(), 0.6);
  srv::GetParameterTypes_Request types_request;
  types_request.names({"use_sim_time", "max_waypoints", "v_nom", "mode", "no_such"});
  const auto types = client.get_types.call(types_request, kCallTimeout);
  ASSERT_TRUE(types.has_value());
  EXPECT_EQ(types->types(), (std::vector<std::uint8_t>{kBool, kInteger, kDouble, kString, 0}));

  // describe: ranges, read_only, choices.
  srv::DescribeParameters_Request describe_request;
  describe_request.names(
      {"v_nom", "rate_hz", "mode", "max_waypoints", "start_type_description_service"});
  const auto described = client.describe.call(describe_request, kCallTimeout);
  ASSERT_TRUE(described.has_value());
  ASSERT_EQ(described->descriptors().size(), 5u);
  EXPECT_EQ(described->descriptors()[4].type(), kBool);
  EXPECT_TRUE(described->descriptors()[4].read_only()) << "as rclcpp declares it";
  const auto& d_v_nom = described->descriptors()[0];
  EXPECT_EQ(d_v_nom.name(), "v_nom");
  EXPECT_EQ(d_v_nom.type(), kDouble);
  EXPECT_FALSE(d_v_nom.read_only());
  ASSERT_EQ(d_v_nom.floating_point_range().size(), 1u);
  EXPECT_DOUBLE_EQ(d_v_nom.floating_point_range()[0].from_value(), 0.0);
  EXPECT_DOUBLE_EQ(d_v_nom.floating_point_range()[0].to_value(), 10.0);
  EXPECT_FALSE(d_v_nom.description().empty());
  EXPECT_TRUE(described->descriptors()[1].read_only()) << "rate_hz sizes the timer";
  EXPECT_TRUE(contains(described->descriptors()[2].additional_constraints(), "pure_pursuit"));
  ASSERT_EQ(described->descriptors()[3].integer_range().size(), 1u);
  EXPECT_EQ(described->descriptors()[3].integer_range()[0].from_value(), 1);

  // set in range: accepted, read back, announced.
  const auto accepted = setOne(client, doubleParameter("v_nom", 0.5));
  ASSERT_TRUE(accepted.has_value());
  EXPECT_TRUE(accepted->successful()) << accepted->reason();
  EXPECT_DOUBLE_EQ(getOne(client, "v_nom")->double_value(), 0.5);
  const auto changed = events.waitFor(
      "/track_controller",
      [](const auto& e) {
        return e.changed_parameters().size() == 1 && e.changed_parameters()[0].name() == "v_nom";
      },
      seconds(5));
  ASSERT_TRUE(changed.has_value()) << "a changed_parameters event for v_nom";
  EXPECT_DOUBLE_EQ(changed->changed_parameters()[0].value().double_value(), 0.5);

  // Refused requests name the parameter and the expectation, and change nothing.
  const auto out_of_range = setOne(client, doubleParameter("v_nom", 20.0));
  ASSERT_TRUE(out_of_range.has_value());
  EXPECT_FALSE(out_of_range->successful());
  EXPECT_TRUE(contains(out_of_range->reason(), "v_nom")) << out_of_range->reason();
  EXPECT_TRUE(contains(out_of_range->reason(), "(0, 10]")) << out_of_range->reason();
  const auto cross_field = setOne(client, doubleParameter("v_min", 0.55));  // v_min > v_nom
  ASSERT_TRUE(cross_field.has_value());
  EXPECT_FALSE(cross_field->successful());
  EXPECT_TRUE(contains(cross_field->reason(), "v_min")) << cross_field->reason();
  const auto read_only = setOne(client, doubleParameter("rate_hz", 20.0));
  ASSERT_TRUE(read_only.has_value());
  EXPECT_FALSE(read_only->successful());
  EXPECT_TRUE(contains(read_only->reason(), "read-only")) << read_only->reason();
  const auto wrong_type = setOne(client, stringParameter("v_align", "fast"));
  ASSERT_TRUE(wrong_type.has_value());
  EXPECT_FALSE(wrong_type->successful());
  EXPECT_TRUE(contains(wrong_type->reason(), "expected double")) << wrong_type->reason();
  const auto unknown = setOne(client, doubleParameter("no_such_parameter", 1.0));
  ASSERT_TRUE(unknown.has_value());
  EXPECT_FALSE(unknown->successful());
  EXPECT_DOUBLE_EQ(getOne(client, "v_nom")->double_value(), 0.5);
  EXPECT_DOUBLE_EQ(getOne(client, "v_min")->double_value(), 0.15);
  EXPECT_DOUBLE_EQ(getOne(client, "rate_hz")->double_value(), 10.0);
  EXPECT_DOUBLE_EQ(getOne(client, "v_align")->double_value(), 0.25);

  // Atomically: one bad value refuses all of them; a good set applies all of them.
  srv::SetParametersAtomically_Request atomic;
  atomic.parameters({doubleParameter("v_align", 0.2), doubleParameter("reach_radius", 99.0)});
  const auto refused = client.set_atomically.call(atomic, kCallTimeout);
  ASSERT_TRUE(refused.has_value());
  EXPECT_FALSE(refused->result().successful());
  EXPECT_TRUE(contains(refused->result().reason(), "reach_radius")) << refused->result().reason();
  EXPECT_DOUBLE_EQ(getOne(client, "v_align")->double_value(), 0.25);
  EXPECT_DOUBLE_EQ(getOne(client, "reach_radius")->double_value(), 0.15);
  atomic.parameters({doubleParameter("v_align", 0.2), doubleParameter("reach_radius", 0.3)});
  const auto applied = client.set_atomically.call(atomic, kCallTimeout);
  ASSERT_TRUE(applied.has_value());
  EXPECT_TRUE(applied->result().successful()) << applied->result().reason();
  EXPECT_DOUBLE_EQ(getOne(client, "v_align")->double_value(), 0.2);
  EXPECT_DOUBLE_EQ(getOne(client, "reach_radius")->double_value(), 0.3);

  // As rclcpp: a get or describe naming an undeclared parameter answers nothing.
  srv::GetParameters_Request bad_get;
  bad_get.names({"v_nom", "no_such"});
  const auto empty = client.get.call(bad_get, kCallTimeout);
  ASSERT_TRUE(empty.has_value());
  EXPECT_TRUE(empty->values().empty());
  EXPECT_EQ(node.stop(), 0);
}

// rcl's ranges are closed: an open bound is served as the closed range with the open side in
// additional_constraints (what rclcpp users write), and the bound itself is refused on set.
TEST_F(ParameterServicesTest, AnOpenBoundIsServedClosedWithItsOpenSideStatedAndRefused) {
  RawParticipant participant(lease_.id());
  Ros2ParamClient client(participant, "/track_controller");
  ChildProcess node({TRACK_CONTROLLER_PATH}, {});
  ASSERT_TRUE(client.waitForServices(seconds(20))) << "all six parameter services";
  srv::DescribeParameters_Request describe_request;
  describe_request.names({"local_plan_lookahead", "odom_timeout"});
  const auto described = client.describe.call(describe_request, kCallTimeout);
  ASSERT_TRUE(described.has_value());
  ASSERT_EQ(described->descriptors().size(), 2u);
  const auto& lookahead = described->descriptors()[0];  // (0, 100] m
  ASSERT_EQ(lookahead.floating_point_range().size(), 1u);
  EXPECT_DOUBLE_EQ(lookahead.floating_point_range()[0].from_value(), 0.0);
  EXPECT_DOUBLE_EQ(lookahead.floating_point_range()[0].to_value(), 100.0);
  EXPECT_EQ(lookahead.additional_constraints(), "in (0, 100]");
  EXPECT_EQ(described->descriptors()[1].additional_constraints(), "") << "[0.001, 60] says it all";

  const double before = getOne(client, "local_plan_lookahead")->double_value();
  const auto at_bound = setOne(client, doubleParameter("local_plan_lookahead", 0.0));
  ASSERT_TRUE(at_bound.has_value());
  EXPECT_FALSE(at_bound->successful());
  EXPECT_EQ(at_bound->reason(),
            "parameter 'local_plan_lookahead': expected double in (0, 100], got double 0");
  EXPECT_DOUBLE_EQ(getOne(client, "local_plan_lookahead")->double_value(), before);
  const auto closed_side = setOne(client, doubleParameter("local_plan_lookahead", 100.0));
  ASSERT_TRUE(closed_side.has_value());
  EXPECT_TRUE(closed_side->successful()) << closed_side->reason();
  EXPECT_DOUBLE_EQ(getOne(client, "local_plan_lookahead")->double_value(), 100.0);
  EXPECT_EQ(node.stop(), 0);
}

// The sim's parameters come from its schema: initial_pose is a double array of 3 elements,
// cmd_timeout is tunable at run time.
TEST_F(ParameterServicesTest, TheSimServesItsSchemaWithAnArrayRow) {
  RawParticipant participant(lease_.id());
  Ros2ParamClient client(participant, "/sim");
  ChildProcess container({CONTAINER_PATH, "--nodes", "sim", "--ros-args", "-p",
                          "sim:initial_pose:=[1.0, 2.0, 0.5]", "-p", "sim:lidar_enabled:=false"},
                         {});
  ASSERT_TRUE(client.waitForServices(seconds(30))) << "all six parameter services";
  constexpr std::uint8_t kDoubleArray = 8;
  srv::DescribeParameters_Request describe_request;
  describe_request.names({"initial_pose", "cmd_timeout", "lidar_columns"});
  const auto described = client.describe.call(describe_request, kCallTimeout);
  ASSERT_TRUE(described.has_value());
  ASSERT_EQ(described->descriptors().size(), 3u);
  const auto& pose = described->descriptors()[0];
  EXPECT_EQ(pose.type(), kDoubleArray);
  EXPECT_TRUE(pose.read_only());
  EXPECT_EQ(pose.additional_constraints(), "3 elements");
  EXPECT_FALSE(described->descriptors()[1].read_only()) << "cmd_timeout is dynamic";
  ASSERT_EQ(described->descriptors()[2].integer_range().size(), 1u);
  EXPECT_EQ(described->descriptors()[2].integer_range()[0].from_value(), 1024);
  EXPECT_EQ(described->descriptors()[2].integer_range()[0].to_value(), 2048);
  const auto given = getOne(client, "initial_pose");
  ASSERT_TRUE(given.has_value());
  EXPECT_EQ(given->type(), kDoubleArray);
  EXPECT_EQ(given->double_array_value(), (std::vector<double>{1.0, 2.0, 0.5}));

  msg::Parameter moved;
  moved.name("initial_pose");
  moved.value().type(kDoubleArray);
  moved.value().double_array_value({0.0, 0.0, 0.0});
  const auto read_only = setOne(client, moved);
  ASSERT_TRUE(read_only.has_value());
  EXPECT_FALSE(read_only->successful());
  EXPECT_TRUE(contains(read_only->reason(), "read-only")) << read_only->reason();
  const auto tuned = setOne(client, doubleParameter("cmd_timeout", 1.5));
  ASSERT_TRUE(tuned.has_value());
  EXPECT_TRUE(tuned->successful()) << tuned->reason();
  EXPECT_DOUBLE_EQ(getOne(client, "cmd_timeout")->double_value(), 1.5);
  const auto out_of_range = setOne(client, doubleParameter("cmd_timeout", 0.0));
  ASSERT_TRUE(out_of_range.has_value());
  EXPECT_FALSE(out_of_range->successful());
  EXPECT_TRUE(contains(out_of_range->reason(), "[0.001, 60]")) << out_of_range->reason();
  EXPECT_DOUBLE_EQ(getOne(client, "cmd_timeout")->double_value(), 1.5);
  EXPECT_EQ(container.stop(), 0);
}

#ifdef BRIDGE_PATH
// The bridge's parameters come from its schema: string arrays with their choices, read-only.
TEST_F(ParameterServicesTest, TheBridgeServesItsSchemaWithStringArrays) {
  RawParticipant participant(lease_.id());
  Ros2ParamClient client(participant, "/bridge");
  ChildProcess bridge({BRIDGE_PATH, "--ros-args", "--params-file", BRIDGE_PARAMS, "-p", "port:=0"},
                      {});
  ASSERT_TRUE(client.waitForServices(seconds(30))) << "all six parameter services";
  constexpr std::uint8_t kStringArray = 9;
  srv::DescribeParameters_Request describe_request;
  describe_request.names({"topic_qos", "port", "service_timeout"});
  const auto described = client.describe.call(describe_request, kCallTimeout);
  ASSERT_TRUE(described.has_value());
  ASSERT_EQ(described->descriptors().size(), 3u);
  const auto& qos = described->descriptors()[0];
  EXPECT_EQ(qos.type(), kStringArray);
  EXPECT_TRUE(qos.read_only());
  EXPECT_EQ(qos.additional_constraints(), "each one of: best_effort reliable latched");
  ASSERT_EQ(described->descriptors()[1].integer_range().size(), 1u);
  EXPECT_EQ(described->descriptors()[1].integer_range()[0].to_value(), 65535);
  ASSERT_EQ(described->descriptors()[2].floating_point_range().size(), 1u);
  EXPECT_DOUBLE_EQ(described->descriptors()[2].floating_point_range()[0].from_value(), 0.1);
  const auto topics = getOne(client, "topics");
  ASSERT_TRUE(topics.has_value());
  EXPECT_EQ(topics->type(), kStringArray);
  const YAML::Node file = YAML::LoadFile(BRIDGE_PARAMS);
  EXPECT_EQ(topics->string_array_value(),
            file["bridge"]["ros__parameters"]["topics"].as<std::vector<std::string>>());
  const auto read_only = setOne(client, doubleParameter("service_timeout", 1.0));
  ASSERT_TRUE(read_only.has_value());
  EXPECT_FALSE(read_only->successful());
  EXPECT_TRUE(contains(read_only->reason(), "read-only")) << read_only->reason();
  EXPECT_EQ(bridge.stop(), 0);
}
#endif

TEST_F(ParameterServicesTest, ADrivingControllerTakesALowerSpeedLimitOnTheNextCycles) {
  RawParticipant participant(lease_.id());
  Ros2ParamClient client(participant, "/track_controller");
  ChildProcess node({TRACK_CONTROLLER_PATH}, {});
  Tester tester(lease_.id());
  ASSERT_TRUE(tester.waitForController(seconds(20)));
  ASSERT_TRUE(client.waitForServices(seconds(20)));
  tester.sendWaypoints(30, 0.5f);
  ASSERT_TRUE(tester.waitForMotion(milliseconds(5000)));
  double fastest = 0.0;
  for (const auto& t : tester.nextTwists(5)) fastest = std::max(fastest, t.linear().x());
  EXPECT_GT(fastest, 0.45) << "driving at the waypoints' 0.5 m/s before the change";

  srv::SetParametersAtomically_Request slower;
  slower.parameters({doubleParameter("v_nom", 0.3), doubleParameter("max_speed", 0.3)});
  const auto reply = client.set_atomically.call(slower, kCallTimeout);
  ASSERT_TRUE(reply.has_value());
  ASSERT_TRUE(reply->result().successful()) << reply->result().reason();
  // Commands already on the wire when the reply was written may still arrive; every command
  // of a later cycle respects the new cap.
  tester.spinFor(milliseconds(150));
  const auto after = tester.nextTwists(5);
  ASSERT_EQ(after.size(), 5u);
  for (const auto& t : after) {
    EXPECT_LE(t.linear().x(), 0.3 + 1e-9);
    EXPECT_GT(t.linear().x(), 0.0) << "still driving";
  }
  EXPECT_EQ(node.stop(), 0);
}

class ContainerParameterServicesTest : public ParameterServicesTest,
                                       public ::testing::WithParamInterface<bool> {};

// With one executor thread, and with --isolated (an executor thread per node).
TEST_P(ContainerParameterServicesTest, EveryNodeOfTheContainerServesItsOwnParameters) {
  RawParticipant participant(lease_.id());
  Ros2ParamClient perception(participant, "/perception");
  Ros2ParamClient planner(participant, "/planner");
  Ros2ParamClient controller(participant, "/track_controller");
  std::vector<std::string> argv = {CONTAINER_PATH, "--nodes",
                                   "perception,planner,track_controller"};
  if (GetParam()) argv.push_back("--isolated");
  ChildProcess container(argv, {});
  ASSERT_TRUE(perception.waitForServices(seconds(30)));
  ASSERT_TRUE(planner.waitForServices(seconds(10)));
  ASSERT_TRUE(controller.waitForServices(seconds(10)));

  // Each answers for itself.
  EXPECT_TRUE(getOne(perception, "voxel_size").has_value());
  EXPECT_FALSE(getOne(perception, "v_nom").has_value());
  EXPECT_TRUE(getOne(planner, "lambda_smoothness").has_value());
  EXPECT_TRUE(getOne(controller, "v_nom").has_value());

  // A dotted perception name lists under its prefix.
  srv::ListParameters_Request crop;
  crop.prefixes({"crop"});
  crop.depth(0);
  const auto listed = perception.list.call(crop, kCallTimeout);
  ASSERT_TRUE(listed.has_value());
  EXPECT_EQ(listed->result().names().size(), 6u);
  EXPECT_EQ(listed->result().prefixes(), std::vector<std::string>{"crop"});

  // Live changes on two nodes of one process; the third is untouched.
  // The core's cross-field rule holds: the speed limit may not fall below nominal_speed (0.6).
  const auto below_nominal = setOne(planner, doubleParameter("max_speed", 0.5));
  ASSERT_TRUE(below_nominal.has_value());
  EXPECT_FALSE(below_nominal->successful());
  EXPECT_TRUE(contains(below_nominal->reason(), "nominal_speed")) << below_nominal->reason();
  EXPECT_DOUBLE_EQ(getOne(planner, "max_speed")->double_value(), 1.0);
  const auto planner_set = setOne(planner, doubleParameter("max_speed", 0.8));
  ASSERT_TRUE(planner_set.has_value());
  EXPECT_TRUE(planner_set->successful()) << planner_set->reason();
  EXPECT_DOUBLE_EQ(getOne(planner, "max_speed")->double_value(), 0.8);
  const auto voxel = setOne(perception, doubleParameter("voxel_size", 0.2));
  ASSERT_TRUE(voxel.has_value());
  EXPECT_TRUE(voxel->successful()) << voxel->reason();
  EXPECT_DOUBLE_EQ(getOne(controller, "max_speed")->double_value(), 1.0);
  const auto read_only = setOne(planner, doubleParameter("robot_width", 2.0));
  ASSERT_TRUE(read_only.has_value());
  EXPECT_FALSE(read_only->successful());
  EXPECT_EQ(container.stop(), 0);
}

INSTANTIATE_TEST_SUITE_P(Threading, ContainerParameterServicesTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? std::string("ThreadPerNode")
                                             : std::string("OneThread");
                         });

void flattenKeys(const YAML::Node& map, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& entry : map) {
    const std::string key = prefix + entry.first.as<std::string>();
    if (entry.second.IsMap()) {
      flattenKeys(entry.second, key + ".", out);
    } else {
      out.insert(key);
    }
  }
}

/// The dynamic parameters docs/parameters.md lists for `node` (its table row).
std::set<std::string> documentedDynamic(const std::string& node) {
  std::ifstream in(std::string(SOURCE_DIR) + "/docs/parameters.md");
  const std::regex name("`([a-z_.]+)`");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| " + node + " |", 0) != 0) continue;
    const std::size_t start = node.size() + 4;
    const std::string cell = line.substr(start, line.find(" |", start) - start);
    std::set<std::string> out;
    for (std::sregex_iterator it(cell.begin(), cell.end(), name), end; it != end; ++it) {
      out.insert((*it)[1]);
    }
    return out;
  }
  return {"(no row for " + node + ")"};
}

TEST_F(ParameterServicesTest, ParameterFilesDeclarationsAndTheDocsTableAgree) {
  RawParticipant participant(lease_.id());
  const std::vector<std::string> nodes = {"perception", "planner", "sim", "track_controller"};
  std::vector<std::unique_ptr<Ros2ParamClient>> clients;
  for (const auto& n : nodes)
    clients.push_back(std::make_unique<Ros2ParamClient>(participant, "/" + n));
  ChildProcess container({CONTAINER_PATH, "--nodes", "perception,planner,sim,track_controller"},
                         {});
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string& node = nodes[i];
    Ros2ParamClient& client = *clients[i];
    ASSERT_TRUE(client.waitForServices(seconds(30))) << node;
    const auto values = fetchAll(client);
    std::vector<std::string> names;
    for (const auto& [name, value] : values) names.push_back(name);
    srv::DescribeParameters_Request request;
    request.names(names);
    const auto described = client.describe.call(request, kCallTimeout);
    ASSERT_TRUE(described.has_value()) << node;
    ASSERT_EQ(described->descriptors().size(), names.size()) << node;
    std::set<std::string> declared, dynamic;
    for (const auto& d : described->descriptors()) {
      if (d.name() != "use_sim_time" && d.name() != "start_type_description_service") {
        declared.insert(d.name());
      }
      if (!d.read_only()) dynamic.insert(d.name());
      EXPECT_FALSE(d.description().empty()) << node << " " << d.name();
    }
    std::set<std::string> in_file;
    const YAML::Node file = YAML::LoadFile(std::string(SOURCE_DIR) + "/params/" + node + ".yaml");
    flattenKeys(file[node]["ros__parameters"], "", in_file);
    EXPECT_EQ(in_file, declared) << "params/" << node << ".yaml against the node's declarations";
    EXPECT_EQ(documentedDynamic(node), dynamic) << "docs/parameters.md against " << node;
  }
  EXPECT_EQ(container.stop(), 0);
}

}  // namespace
}  // namespace orchard_nav::test
