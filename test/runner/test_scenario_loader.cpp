// The scenario loader: the shipped files load, and an unknown key, a wrong type or an
// out-of-range value is an error naming the file and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "orchard_nav/runner/scenario.hpp"

using orchard_nav::runner::loadScenario;
using orchard_nav::runner::ObstacleSource;
using orchard_nav::runner::parseScenario;
using orchard_nav::runner::Scenario;
using orchard_nav::runner::ScenarioKind;

namespace {

// The message of the std::invalid_argument thrown by parsing `text` as file "s.yaml".
std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, "s.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ScenarioLoader, ShippedAvoidanceFileMatchesThePaperSetup) {
  const auto s = loadScenario(std::string(ORCHARD_NAV_SCENARIO_DIR) + "/orchard_avoidance.yaml");
  EXPECT_EQ(s.kind, ScenarioKind::kOrchardAvoidance);
  EXPECT_EQ(s.trials, 10);  // Smooth-Planner Table 1: N = 10
  ASSERT_EQ(s.seeds.size(), 10u);
  EXPECT_EQ(s.seeds.front(), 1);  // seeds: 1 -> 1, 2, ..., 10
  EXPECT_EQ(s.seeds.back(), 10);
  EXPECT_DOUBLE_EQ(s.task.speed, 0.6);
  EXPECT_DOUBLE_EQ(s.world.rows.spacing, 4.5);
  EXPECT_DOUBLE_EQ(s.row_half_width, 2.25);  // half the row spacing
  ASSERT_EQ(s.world.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.world.boxes[0].y, 0.0);  // on the path
  // Table 1 for both trackers of /local_plan: Pure Pursuit checked, the clipped P2P law aimed
  // 0.3 m ahead on the plan reported (its margin is just below 0.90 m).
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[0].name, "pure_pursuit");
  EXPECT_TRUE(s.variants[0].checked);
  EXPECT_EQ(s.variants[1].name, "clipped_p2p");
  EXPECT_FALSE(s.variants[1].checked);
  const auto& p2p = s.variants[1].node_parameters.at("track_controller");
  ASSERT_EQ(p2p.size(), 2u);
  EXPECT_EQ(p2p[0], std::make_pair(std::string("local_plan_mode"), std::string("clipped_p2p")));
  EXPECT_EQ(p2p[1].first, "local_plan_aim_distance");
  EXPECT_DOUBLE_EQ(std::stod(p2p[1].second), 0.3);
}

TEST(ScenarioLoader, ShippedPatternsAndSmokeFilesLoad) {
  const auto p = loadScenario(std::string(ORCHARD_NAV_SCENARIO_DIR) + "/waypoint_patterns.yaml");
  EXPECT_EQ(p.kind, ScenarioKind::kWaypointPatterns);
  EXPECT_EQ(p.matrix.patterns.size() * p.matrix.spacings.size() * p.matrix.controllers.size(), 27u);
  // Table 2 under the paper's RTK conditions first, then the noisier profile, then the clip
  // at the vehicle's own turning limit.
  ASSERT_EQ(p.matrix.conditions.size(), 3u);
  EXPECT_EQ(p.matrix.conditions[0].name, "paper");
  EXPECT_EQ(p.matrix.conditions[0].localisation_profile, "rtk");
  EXPECT_DOUBLE_EQ(p.matrix.conditions[0].min_turning_radius, 0.10);
  EXPECT_EQ(p.matrix.conditions[1].localisation_profile, "gnss");
  EXPECT_DOUBLE_EQ(p.matrix.conditions[2].min_turning_radius, 0.40);
  const auto c = loadScenario(std::string(ORCHARD_NAV_SCENARIO_DIR) + "/ci_smoke.yaml");
  EXPECT_EQ(c.trials, 1);
}

TEST(ScenarioLoader, ShippedAblationTurnsEveryExtensionOffInItsPaperPureRow) {
  const auto a =
      loadScenario(std::string(ORCHARD_NAV_SCENARIO_DIR) + "/orchard_avoidance_ablation.yaml");
  ASSERT_FALSE(a.variants.empty());
  const auto& pure = a.variants.front();
  EXPECT_EQ(pure.name, "paper_pure");
  EXPECT_FALSE(pure.checked);
  std::map<std::string, std::string> planner(pure.node_parameters.at("planner").begin(),
                                             pure.node_parameters.at("planner").end());
  for (const char* flag : {"rejoin_blend", "free_start_acceleration", "start_from_previous_plan",
                           "start_speed_recovery", "start_on_previous_plan", "retry_push_anchors",
                           "astar_two_tier", "astar_side_hysteresis", "brake_before_collision"}) {
    EXPECT_EQ(planner[flag], "false") << flag;
  }
  EXPECT_DOUBLE_EQ(std::stod(planner["lambda_path"]), 0.0);
  EXPECT_DOUBLE_EQ(std::stod(planner["clearance_margin"]), 0.0);
  EXPECT_EQ(pure.node_parameters.at("track_controller")[0],
            std::make_pair(std::string("control_on_plan"), std::string("false")));
  // The default row overrides nothing and is the only one checked.
  const auto last = std::find_if(a.variants.begin(), a.variants.end(),
                                 [](const auto& v) { return v.name == "default"; });
  ASSERT_NE(last, a.variants.end());
  EXPECT_TRUE(last->node_parameters.empty());
  EXPECT_EQ(
      std::count_if(a.variants.begin(), a.variants.end(), [](const auto& v) { return v.checked; }),
      1);
}

TEST(ScenarioLoader, GoodInlineFileKeepsEveryValue) {
  const auto s = parseScenario(R"(
kind: orchard_avoidance
trials: 2
seeds: [7, 9]
real_time_factor: 1.5
obstacle_source: oracle
robot: {length: 1.2, width: 0.8}
task: {start: [1.0, -0.5], length: 8.0}
world: {rows: {count: 2, spacing: 5.0}}
nodes: {planner: {horizon: 6.0, lambda_path: [1, 2]}}
)",
                               "s.yaml");
  EXPECT_EQ(s.seeds, (std::vector<std::int64_t>{7, 9}));
  // Trials past the list (--trials 4) count on from the last seed: 7, 9, 10, 11.
  EXPECT_EQ(trialSeed(s, 1), 9);
  EXPECT_EQ(trialSeed(s, 2), 10);
  EXPECT_EQ(trialSeed(s, 3), 11);
  EXPECT_DOUBLE_EQ(s.real_time_factor, 1.5);
  EXPECT_EQ(s.obstacle_source, ObstacleSource::kOracle);
  EXPECT_DOUBLE_EQ(s.robot_length, 1.2);
  EXPECT_DOUBLE_EQ(s.task.start_x, 1.0);
  EXPECT_DOUBLE_EQ(s.task.start_y, -0.5);
  EXPECT_DOUBLE_EQ(s.task.speed, 0.6);      // default kept
  EXPECT_DOUBLE_EQ(s.row_half_width, 2.5);  // 5.0 / 2
  ASSERT_EQ(s.node_parameters.at("planner").size(), 2u);
  EXPECT_EQ(s.node_parameters.at("planner")[0].first, "horizon");
  EXPECT_EQ(s.node_parameters.at("planner")[0].second, "6.0");
  EXPECT_EQ(s.node_parameters.at("planner")[1].second, "[1, 2]");
}

TEST(ScenarioLoader, VariantsCarryTheirOwnOverridesAndChecks) {
  const Scenario s = parseScenario(R"(kind: orchard_avoidance
nodes: {planner: {horizon: 6.0}}
variants:
  - {name: clipped_p2p, nodes: {track_controller: {local_plan_mode: clipped_p2p}}}
  - {name: paper_pure, checked: false, nodes: {planner: {rejoin_blend: false}}}
  - {name: default}
)",
                                   "s.yaml");
  ASSERT_EQ(s.variants.size(), 3u);
  EXPECT_EQ(s.variants[0].name, "clipped_p2p");
  EXPECT_TRUE(s.variants[0].checked);
  EXPECT_EQ(s.variants[0].node_parameters.at("track_controller")[0].second, "clipped_p2p");
  EXPECT_FALSE(s.variants[1].checked);
  EXPECT_EQ(s.variants[1].node_parameters.at("planner")[0].first, "rejoin_blend");
  EXPECT_TRUE(s.variants[2].node_parameters.empty());
  EXPECT_EQ(s.node_parameters.at("planner")[0].first, "horizon");  // the shared ones stay
}

TEST(ScenarioLoader, BadVariantsAreNamed) {
  EXPECT_NE(errorOf("kind: orchard_avoidance\nvariants: []\n").find("variants"), std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nvariants: [{name: A b}]\n").find("variants[0].name"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nvariants: [{name: a}, {name: a}]\n").find("twice"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nvariants: [{name: a, checked: 3}]\n")
                .find("variants[0].checked"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nvariants: [{name: a, nodes: {x: {}}}]\n")
                .find("variants[0].nodes.x"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nvariants: [{name: a, nodes: {planner: {seed: 1}}}]\n")
                .find("set by the runner"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: waypoint_patterns\nvariants: [{name: a}]\n").find("only for kind"),
            std::string::npos);
}

TEST(ScenarioLoader, UnknownKeysAreNamedWithTheFile) {
  EXPECT_NE(errorOf("kind: orchard_avoidance\ntrails: 3\n").find("s.yaml: trails: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\ntask: {lenght: 3}\n").find("s.yaml: task.lenght"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nworld: {rows: {cnt: 3}}\n").find("s.yaml: world"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nnodes: {localizer: {}}\n").find("nodes.localizer"),
            std::string::npos);
}

TEST(ScenarioLoader, WrongTypesAndRangesAreNamed) {
  EXPECT_NE(errorOf("kind: orchard_avoidance\ntask: {speed: fast}\n")
                .find("s.yaml: task.speed: expected a number, got 'fast'"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\ntrials: 1.5\n").find("trials: expected an integer"),
            std::string::npos);
  EXPECT_NE(
      errorOf("kind: orchard_avoidance\ntrials: 0\n").find("trials: expected an integer in [1"),
      std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nrobot: 3\n").find("robot: expected a map"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: circles\n").find("kind: expected one of"), std::string::npos);
  EXPECT_NE(errorOf("trials: 1\n").find("kind: missing"), std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\ntrials: 3\nseeds: [1, 2]\n").find("seeds: lists 2"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: waypoint_patterns\npatterns: {controllers: [mpc]}\n")
                .find("patterns.controllers[0]"),
            std::string::npos);
  EXPECT_NE(errorOf("kind: orchard_avoidance\nnodes: {sim: {seed: 3}}\n").find("nodes.sim.seed"),
            std::string::npos);
}

TEST(ScenarioLoader, PatternConditionsAreValidated) {
  const auto one = parseScenario("kind: waypoint_patterns\n", "s.yaml");
  ASSERT_EQ(one.matrix.conditions.size(), 1u);  // none given: the nodes' own parameters
  EXPECT_TRUE(one.matrix.conditions[0].localisation_profile.empty());
  EXPECT_EQ(one.matrix.conditions[0].min_turning_radius, 0.0);
  const auto two = parseScenario(
      "kind: waypoint_patterns\npatterns:\n  conditions:\n    - {name: a, localisation_profile: "
      "gnss}\n    - {name: b-2, min_turning_radius: 0.5}\n",
      "s.yaml");
  ASSERT_EQ(two.matrix.conditions.size(), 2u);
  EXPECT_EQ(two.matrix.conditions[0].localisation_profile, "gnss");
  EXPECT_EQ(two.matrix.conditions[0].min_turning_radius, 0.0);
  EXPECT_EQ(two.matrix.conditions[1].name, "b-2");
  EXPECT_DOUBLE_EQ(two.matrix.conditions[1].min_turning_radius, 0.5);
  const std::string head = "kind: waypoint_patterns\npatterns:\n  conditions: ";
  EXPECT_NE(errorOf(head + "[]\n").find("patterns.conditions: expected a non-empty list"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "[{localisation_profile: rtk}]\n").find("conditions[0].name: missing"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "[{name: a/b}]\n").find("conditions[0].name: expected letters"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "[{name: a}, {name: a}]\n").find("conditions[1].name: used twice"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "[{name: a, localisation_profile: ppp}]\n")
                .find("conditions[0].localisation_profile: expected one of gnss, rtk"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "[{name: a, min_turning_radius: 0}]\n")
                .find("conditions[0].min_turning_radius: expected a number in (0"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "[{name: a, kappa: 3}]\n").find("conditions[0].kappa: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "[3]\n").find("conditions[0]: expected a map"), std::string::npos);
}
