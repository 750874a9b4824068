// Feasibility report: behind, too tight for R_min, speed above the cap.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/controller/feasibility.hpp"
#include "orchard_nav/controller/track_controller.hpp"

namespace orchard_nav::controller {
namespace {

constexpr double kRmin = 0.10;
constexpr double kReach = 0.15;
constexpr double kVmax = 1.0;

Mission line(std::vector<Pose2D> poses, double speed = 0.5) {
  return Mission::fromPosesAndSpeeds(poses, std::vector<double>(poses.size(), speed));
}

TEST(Feasibility, StraightAheadIsFeasible) {
  const FeasibilityReport r = checkFeasibility(line({{1, 0, 0}, {2, 0, 0}, {3, 0.5, 0}}), 0,
                                               {0, 0, 0}, kRmin, kReach, kVmax);
  EXPECT_TRUE(r.feasible());
}

TEST(Feasibility, WaypointBehindTheRobotIsListed) {
  // Robot at origin facing +x, first waypoint at (-1, 0.5): dx = -1 < 0 -> behind.
  const FeasibilityReport r =
      checkFeasibility(line({{-1, 0.5, 0}}), 0, {0, 0, 0}, kRmin, kReach, kVmax);
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_EQ(r.issues[0].index, 0u);
  EXPECT_EQ(r.issues[0].reason, FeasibilityReason::kBehind);
  EXPECT_DOUBLE_EQ(r.issues[0].dx, -1.0);
  EXPECT_NE(r.issues[0].message.find("behind"), std::string::npos);
}

TEST(Feasibility, TooTightForRminIsListed) {
  // Robot facing +y at (1, 1). Waypoint (1.1, 1.2) is at dx = 0.2, dy = -0.1 in its frame
  // (0.22 m away, beyond reach): R = (0.04 + 0.01) / 0.2 = 0.25 m, too tight for R_min = 0.3,
  // fine for R_min = 0.2. Waypoint (1.05, 1.3): dx = 0.3, dy = -0.05, R = 0.0925 / 0.1 = 0.925 m.
  const Pose2D robot{1, 1, M_PI / 2.0};
  const Mission m = line({{1.05, 1.3, 0}});
  const Mission far = line({{1.1, 1.2, 0}});
  const FeasibilityReport tight = checkFeasibility(far, 0, robot, 0.3, kReach, kVmax);
  ASSERT_EQ(tight.issues.size(), 1u);
  EXPECT_EQ(tight.issues[0].reason, FeasibilityReason::kTurnTooTight);
  EXPECT_NEAR(tight.issues[0].required_radius, 0.25, 1e-12);
  EXPECT_NEAR(tight.issues[0].dx, 0.2, 1e-12);
  EXPECT_NEAR(tight.issues[0].dy, -0.1, 1e-12);
  EXPECT_TRUE(checkFeasibility(far, 0, robot, 0.2, kReach, kVmax).feasible());
  EXPECT_TRUE(checkFeasibility(m, 0, robot, kRmin, kReach, kVmax).feasible());
}

TEST(Feasibility, LaterWaypointsUseTheArrivalHeading) {
  // W0 = (1, 0) reached heading +x; W1 = (0.5, 0.5) is then behind (dx = -0.5) although it is
  // ahead of the robot's start pose. W2 = (0.5, 1.5) is reached from W1 heading (-1, 1)/sqrt2:
  // in that frame dx = sin(135 deg) = 0.707 > 0, dy = cos(135 deg) = -0.707: R = 0.707, fine.
  const FeasibilityReport r = checkFeasibility(line({{1, 0, 0}, {0.5, 0.5, 0}, {0.5, 1.5, 0}}), 0,
                                               {0, 0, 0}, kRmin, kReach, kVmax);
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_EQ(r.issues[0].index, 1u);
  EXPECT_EQ(r.issues[0].reason, FeasibilityReason::kBehind);
  EXPECT_NEAR(r.issues[0].dx, -0.5, 1e-12);
}

TEST(Feasibility, FirstWaypointAtTheRobotIsSkipped) {
  // W0 = robot position (within reach): not listed; W1 judged from the robot pose.
  const FeasibilityReport r =
      checkFeasibility(line({{0, 0, 0}, {2, 0, 0}}), 0, {0.05, 0, 0}, kRmin, kReach, kVmax);
  EXPECT_TRUE(r.feasible());
}

TEST(Feasibility, SpeedAboveTheCapIsListed) {
  const FeasibilityReport r =
      checkFeasibility(line({{1, 0, 0}}, 3.0), 0, {0, 0, 0}, kRmin, kReach, kVmax);
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_EQ(r.issues[0].reason, FeasibilityReason::kSpeedAboveLimit);
}

TEST(Feasibility, ControllerReportsOnSetMission) {
  TrackController c;
  const FeasibilityReport r =
      c.setMission(line({{1, 0, 0}, {2, 0, 0}, {1.5, 0.1, 0}}), {0, 0, 0}, 0.0);
  // W2 = (1.5, 0.1) after arriving at W1 heading +x: dx = -0.5 -> behind.
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_EQ(r.issues[0].index, 2u);
  EXPECT_EQ(toString(r.issues[0].reason), "behind");
}

TEST(Feasibility, RejectsBadArguments) {
  EXPECT_THROW(checkFeasibility(line({{1, 0, 0}}), 0, {0, 0, 0}, 0.0, kReach, kVmax),
               std::invalid_argument);
  EXPECT_THROW(checkFeasibility(line({{1, 0, 0}}), 0, {std::nan(""), 0, 0}, kRmin, kReach, kVmax),
               std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::controller
