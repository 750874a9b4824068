// `ros2 param dump` output, loaded back with --params-file, starts a node with the same values:
// the perception node (nested names) and the planner (every planner::Parameters row).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "child_process.hpp"
#include "ros2_param_dump.hpp"

namespace orchard_nav::test {
namespace {

TEST(Ros2ParamDumpFormat, FloatsAsPythonRepr) {
  EXPECT_EQ(pythonFloat(0.6), "0.6");
  EXPECT_EQ(pythonFloat(10.0), "10.0");
  EXPECT_EQ(pythonFloat(4194304.0), "4194304.0");
  EXPECT_EQ(pythonFloat(1e-05), "1.0e-05");
  EXPECT_EQ(pythonFloat(2.5e-07), "2.5e-07");
  EXPECT_EQ(pythonFloat(1e16), "1.0e+16");
  EXPECT_EQ(pythonFloat(-0.25), "-0.25");
  EXPECT_EQ(pythonFloat(0.0001), "0.0001");
}

/// A copy of the parameter file `path` under the name `copy` whose `<node>:` section applies to
/// every node (`/**:`), for a node started under another name.
std::string forAnyNode(const std::string& path, const std::string& node, const std::string& copy) {
  std::ifstream in(path);
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const std::string key = "\n" + node + ":\n";
  const auto at = text.find(key);
  EXPECT_NE(at, std::string::npos) << path << " has no '" << node << ":' section";
  if (at != std::string::npos) text.replace(at, key.size(), "\n/**:\n");
  std::ofstream(copy) << text;
  return copy;
}

/// Starts `argv` with the node renamed to `name` (unique to this test process, so that no other
/// node of that name on the host can answer for it), dumps it as `ros2 param dump` would,
/// starts the same executable from the dump alone (the dump's key is the renamed node's fully
/// qualified name) and returns both parameter sets (empty on a failure, reported).
std::pair<std::map<std::string, msg::ParameterValue>, std::map<std::string, msg::ParameterValue>>
dumpAndReload(RawParticipant& participant, std::vector<std::string> argv, const std::string& name,
              const std::string& dump_path, std::string& dump) {
  const std::string fq_name = "/" + name;
  argv.insert(argv.begin() + 2, {"-r", "__node:=" + name});  // after the executable, --ros-args
  Ros2ParamClient client(participant, fq_name);
  std::map<std::string, msg::ParameterValue> before;
  {
    ChildProcess node(argv, {});
    EXPECT_TRUE(client.waitForServices(seconds(20)));
    before = fetchAll(client);
    EXPECT_EQ(node.stop(), 0);
  }
  dump = ros2ParamDump(fq_name, before);
  std::ofstream(dump_path) << dump;
  // Wait until the first node's services are gone, then start one from the dump alone.
  const auto gone = std::chrono::steady_clock::now() + seconds(10);
  while (client.get.available() && std::chrono::steady_clock::now() < gone) {
    std::this_thread::sleep_for(milliseconds(50));
  }
  ChildProcess node(
      {argv.front(), "--ros-args", "-r", "__node:=" + name, "--params-file", dump_path}, {});
  EXPECT_TRUE(client.waitForServices(seconds(20)));
  auto after = fetchAll(client);
  EXPECT_EQ(node.stop(), 0);
  return {before, after};
}

/// Every value of `before` is in `after`, with the same type and the same value exactly.
void expectSameValues(const std::map<std::string, msg::ParameterValue>& before,
                      const std::map<std::string, msg::ParameterValue>& after,
                      const std::string& dump) {
  ASSERT_EQ(after.size(), before.size()) << dump;
  for (const auto& [name, value] : before) {
    ASSERT_EQ(after.count(name), 1u) << name;
    const auto& v = after.at(name);
    EXPECT_EQ(v.type(), value.type()) << name;
    EXPECT_EQ(v.bool_value(), value.bool_value()) << name;
    EXPECT_EQ(v.integer_value(), value.integer_value()) << name;
    EXPECT_EQ(v.double_value(), value.double_value()) << name;  // exact: repr round-trips
    EXPECT_EQ(v.string_value(), value.string_value()) << name;
  }
}

TEST_F(ParameterServicesTest, ADumpLoadedBackWithParamsFileGivesTheSameValues) {
  RawParticipant participant(lease_.id());
  std::string dump;
  const auto [before, after] = dumpAndReload(
      participant,
      {PERCEPTION_PATH, "--ros-args", "--params-file",
       forAnyNode(PERCEPTION_PARAMS, "perception",
                  ::testing::TempDir() + "perception_any_" + std::to_string(lease_.id()) + ".yaml"),
       "-p", "voxel_size:=0.15", "-p", "crop.max_x:=17.5"},
      "perception_dump_" + std::to_string(getpid()),
      ::testing::TempDir() + "perception_dump_" + std::to_string(lease_.id()) + ".yaml", dump);
  ASSERT_GT(before.size(), 20u);
  ASSERT_EQ(before.count("crop.max_x"), 1u);
  EXPECT_DOUBLE_EQ(before.at("crop.max_x").double_value(), 17.5);
  EXPECT_EQ(before.at("sensor_frame").string_value(), "os_sensor");
  EXPECT_NE(dump.find("\n    crop:\n      max_x: 17.5\n"), std::string::npos) << dump;
  expectSameValues(before, after, dump);
}

TEST_F(ParameterServicesTest, APlannerDumpLoadedBackWithParamsFileGivesTheSameValues) {
  RawParticipant participant(lease_.id());
  std::string dump;
  // Values away from the defaults, one of each kind: a double that is not exact in binary, an
  // integer, a bool and a small exponent (Python prints 2.5e-05 as "2.5e-05").
  const auto [before, after] = dumpAndReload(
      participant,
      {PLANNER_PATH, "--ros-args", "--params-file",
       forAnyNode(PLANNER_PARAMS, "planner",
                  ::testing::TempDir() + "planner_any_" + std::to_string(lease_.id()) + ".yaml"),
       "-p", "max_speed:=0.7", "-p", "max_iterations:=150", "-p", "hot_start:=false", "-p",
       "relative_cost_tolerance:=2.5e-05"},
      "planner_dump_" + std::to_string(getpid()),
      ::testing::TempDir() + "planner_dump_" + std::to_string(lease_.id()) + ".yaml", dump);
  ASSERT_GT(before.size(), 40u);
  EXPECT_DOUBLE_EQ(before.at("max_speed").double_value(), 0.7);
  EXPECT_EQ(before.at("max_iterations").integer_value(), 150);
  EXPECT_FALSE(before.at("hot_start").bool_value());
  EXPECT_NE(dump.find("\n    relative_cost_tolerance: 2.5e-05\n"), std::string::npos) << dump;
  EXPECT_NE(dump.find("\n    hot_start: false\n"), std::string::npos) << dump;
  expectSameValues(before, after, dump);
}

}  // namespace
}  // namespace orchard_nav::test
