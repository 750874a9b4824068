// The closed loop's `nodes.<node>.<parameter>` overrides go through the nodes' schemas: any row
// of the planner, perception or track controller schema is set with its type and range checked,
// the controller's local_plan_* set the core's steering, and what no schema has is refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "orchard_nav/closed_loop/scenario_config.hpp"
#include "orchard_nav/runner/scenario.hpp"

namespace orchard_nav::closed_loop {
namespace {

const std::string kBase = R"(kind: orchard_avoidance
trials: 1
robot: {length: 1.0, width: 0.75}
task: {start: [0.0, 0.0], length: 12.0, speed: 0.6, spacing: 0.5}
)";

ClosedLoopConfig configWith(const std::string& nodes) {
  return configFromScenario(runner::parseScenario(kBase + "nodes:\n" + nodes, "s.yaml"), 0);
}

std::string errorOf(const std::string& nodes) {
  try {
    configWith(nodes);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioConfig, OverridesSetTheRowsOfEachNodesSchema) {
  const ClosedLoopConfig c = configWith(
      "  planner: {max_speed: 0.8, max_iterations: 120, hot_start: false}\n"
      "  perception: {crop.max_z: 1.1, ground.rank: 4}\n"
      "  track_controller: {local_plan_mode: clipped_p2p, local_plan_lookahead: 0.6,"
      " reach_radius: 0.2}\n");
  EXPECT_DOUBLE_EQ(c.planner.max_speed, 0.8);
  EXPECT_EQ(c.planner.max_iterations, 120);
  EXPECT_FALSE(c.planner.hot_start);
  EXPECT_DOUBLE_EQ(c.perception.crop.max_z, 1.1);
  EXPECT_EQ(c.perception.ground.rank, 4);
  EXPECT_EQ(c.controller.mode, controller::Mode::kClippedP2P);
  EXPECT_DOUBLE_EQ(c.controller.lookahead_distance, 0.6);
  EXPECT_DOUBLE_EQ(c.controller.reach_radius, 0.2);
}

TEST(ScenarioConfig, PlanFollowingSettingsAndExtensionFlagsAreOverridden) {
  const ClosedLoopConfig c = configWith(
      "  planner: {rejoin_blend: false, rejoin_length_per_offset: 1.5, astar_two_tier: false}\n"
      "  track_controller: {local_plan_spacing: 0.8, control_on_plan: false}\n");
  EXPECT_FALSE(c.planner.rejoin_blend);
  EXPECT_DOUBLE_EQ(c.planner.rejoin_length_per_offset, 1.5);
  EXPECT_FALSE(c.planner.astar_two_tier);
  EXPECT_TRUE(c.planner.retry_push_anchors);  // untouched: the default
  EXPECT_DOUBLE_EQ(c.local_plan_spacing, 0.8);
  EXPECT_FALSE(c.control_on_plan);
  EXPECT_DOUBLE_EQ(configWith("  track_controller: {local_plan_spacing: 0}\n").local_plan_spacing,
                   0.0);
  const std::string spacing = errorOf("  track_controller: {local_plan_spacing: 0.01}\n");
  EXPECT_NE(spacing.find("nodes.track_controller.local_plan_spacing"), std::string::npos)
      << spacing;
  const std::string flag = errorOf("  track_controller: {control_on_plan: maybe}\n");
  EXPECT_NE(flag.find("nodes.track_controller.control_on_plan"), std::string::npos) << flag;
}

TEST(ScenarioConfig, BadOverridesNameTheKeyAndTheExpectation) {
  const std::string range = errorOf("  planner: {max_speed: -1.0}\n");
  EXPECT_NE(range.find("nodes.planner.max_speed"), std::string::npos) << range;
  EXPECT_NE(range.find("a double in (0, 100]"), std::string::npos) << range;
  const std::string type = errorOf("  planner: {max_iterations: many}\n");
  EXPECT_NE(type.find("nodes.planner.max_iterations: expected an integer"), std::string::npos)
      << type;
  const std::string choice = errorOf("  track_controller: {local_plan_mode: fast}\n");
  EXPECT_NE(choice.find("one of clipped_p2p unclipped_p2p pure_pursuit"), std::string::npos)
      << choice;
  const std::string unknown = errorOf("  planner: {no_such: 1}\n");
  EXPECT_NE(unknown.find("nodes.planner.no_such: not supported"), std::string::npos) << unknown;
  const std::string cross = errorOf("  planner: {max_speed: 0.5}\n");  // nominal 0.6 > 0.5
  EXPECT_NE(cross.find("'nominal_speed'"), std::string::npos) << cross;
}

}  // namespace
}  // namespace orchard_nav::closed_loop
