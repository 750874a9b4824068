// Finite-state machine: transitions, speeds, pause timing, start/stop/reset semantics.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/controller/track_controller.hpp"

namespace orchard_nav::controller {
namespace {

Mission mission(std::vector<Pose2D> poses, std::vector<double> speeds) {
  return Mission::fromPosesAndSpeeds(poses, speeds);
}

// W0 (1,0) 0.5 m/s, W1 (2,0) pause, W2 (3,0) 0.5 m/s (last).
Mission pauseMission() { return mission({{1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {0.5, 0.0, 0.5}); }

// Sets pauseMission() with the robot on W0, then drives it to 0.05 m before W1 at time t.
Command arriveAtPause(TrackController& c, double t) {
  c.setMission(pauseMission(), {1, 0, 0}, t - 0.2);
  c.update({1, 0, 0}, t - 0.1);  // W0 reached
  return c.update({1.95, 0, 0}, t);
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(Fsm, IdleWithoutMission) {
  TrackController c;
  const Command cmd = c.update({0, 0, 0}, 0.0);
  EXPECT_EQ(cmd.state, State::kIdle);
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_EQ(cmd.omega, 0.0);
  const ServiceResult r = c.start();
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(contains(r.message, "no mission"));
}

TEST(Fsm, AlignIsAForwardArcAtAlignSpeed) {
  // Waypoint 2 m to the left: dtheta = pi/2 > 0.4 -> Align. The law gives (pi/2) / 2 = 0.7854,
  // the forward arc through the waypoint (eq. 12) 2 dy / (dx^2 + dy^2) = 4 / 4 = 1; Align turns
  // on the tighter of the two: kappa = 1, v = v_align = 0.25 (profile speed 0.5 is higher).
  TrackController c;
  c.setMission(mission({{0, 2, 0}}, {0.5}), {0, 0, 0}, 0.0);
  const Command cmd = c.update({0, 0, 0}, 0.0);
  EXPECT_EQ(cmd.state, State::kAlign);
  EXPECT_DOUBLE_EQ(cmd.v, 0.25);
  EXPECT_NEAR(cmd.kappa, 1.0, 1e-12);
  EXPECT_NEAR(cmd.omega, 0.25, 1e-12);
  EXPECT_GT(cmd.v, 0.0);  // never in place
}

TEST(Fsm, AlignKeepsTheLawWhereItTurnsTighterThanTheArc) {
  // Waypoint behind-left at (-1, 1): dtheta = 3/4 pi, d = sqrt(2): law 2.3562 / 1.4142 = 1.6661,
  // arc 2 / 2 = 1: the law is the tighter.
  TrackController c;
  c.setMission(mission({{-1, 1, 0}}, {0.5}), {0, 0, 0}, 0.0);
  EXPECT_NEAR(c.update({0, 0, 0}, 0.0).kappa, 0.75 * M_PI / std::sqrt(2.0), 1e-12);
}

TEST(Fsm, WithoutAlignOnArcAlignIsThePapersLawAlone) {
  // The waypoint of AlignIsAForwardArcAtAlignSpeed: kappa = (pi/2) / 2.
  Parameters p;
  p.align_on_arc = false;
  TrackController c(p);
  c.setMission(mission({{0, 2, 0}}, {0.5}), {0, 0, 0}, 0.0);
  EXPECT_NEAR(c.update({0, 0, 0}, 0.0).kappa, M_PI / 4.0, 1e-12);
  // Inside the tightest turn (AlignGoesStraightWhileTheWaypointIsInsideTheTightestTurn) the
  // clipped law turns at kappa_max instead of going straight.
  p.min_turning_radius = 0.5;
  TrackController clipped(p);
  clipped.setMission(mission({{0.1, 0.3, 0}}, {0.5}), {0, 0, 0}, 0.0);
  EXPECT_DOUBLE_EQ(clipped.update({0, 0, 0}, 0.0).kappa, 2.0);
}

TEST(Fsm, WithoutFinishAbeamTheLastWaypointFinishesOnEnteringReachRadius) {
  for (Mode mode : {Mode::kClippedP2P, Mode::kPurePursuit}) {
    Parameters p;
    p.mode = mode;
    p.finish_abeam = false;
    TrackController c(p);
    c.setMission(mission({{0, 0, 0}, {2, 0, 0}}, {0.5, 0.5}), {0, 0, 0}, 0.0);
    c.update({0, 0, 0}, 0.0);
    EXPECT_EQ(c.update({1.84, 0, 0}, 0.1).state, State::kGoto) << toString(mode);
    EXPECT_EQ(c.update({1.9, 0.05, 0}, 0.2).state, State::kFinished) << toString(mode);
  }
}

TEST(Fsm, GotoUsesTheProfileSpeed) {
  // Waypoint 5 m ahead, speed 0.5, remaining 5 m > slow-down distance 1 m: v = 0.5, kappa = 0.
  TrackController c;
  c.setMission(mission({{5, 0, 0}}, {0.5}), {0, 0, 0}, 0.0);
  const Command cmd = c.update({0, 0, 0}, 0.0);
  EXPECT_EQ(cmd.state, State::kGoto);
  EXPECT_DOUBLE_EQ(cmd.v, 0.5);
  EXPECT_DOUBLE_EQ(cmd.kappa, 0.0);
}

TEST(Fsm, SlowsToVminNearTheGoal) {
  // Last waypoint 0.6 m ahead: v = v_min + (0.5 - v_min) * 0.6 / 1.0 = 0.15 + 0.35 * 0.6 = 0.36.
  TrackController c;
  c.setMission(mission({{0.6, 0, 0}}, {0.5}), {0, 0, 0}, 0.0);
  EXPECT_NEAR(c.update({0, 0, 0}, 0.0).v, 0.36, 1e-12);
  // At 0.2 m (not yet reached): 0.15 + 0.35 * 0.2 = 0.22.
  EXPECT_NEAR(c.update({0.4, 0, 0}, 0.1).v, 0.22, 1e-12);
}

TEST(Fsm, HeadingToleranceSwitchesAlignAndGoto) {
  // Waypoint at distance 4 with bearing 0.3 rad (< 0.4): Goto. Then 0.5 rad (> 0.4): Align.
  TrackController c;
  c.setMission(mission({{4 * std::cos(0.3), 4 * std::sin(0.3), 0}}, {0.5}), {0, 0, 0}, 0.0);
  EXPECT_EQ(c.update({0, 0, 0}, 0.0).state, State::kGoto);
  EXPECT_EQ(c.update({0, 0, -0.2}, 0.1).state, State::kAlign);  // error 0.5
  EXPECT_EQ(c.update({0, 0, 0.0}, 0.2).state, State::kGoto);    // back to 0.3
}

TEST(Fsm, ClipOnlyInClippedMode) {
  // Goto (dtheta within 0.4): waypoint (0.2, 0.06), d = 0.2088 < eps = 0.25, dtheta =
  // atan2(0.06, 0.2) = 0.2915, kappa = 0.2915 / 0.25 = 1.1659. With R_min = 2 (kappa_max 0.5):
  // clipped -> 0.5.
  Parameters p;
  p.min_turning_radius = 2.0;
  TrackController clipped(p);
  p.mode = Mode::kUnclippedP2P;
  TrackController unclipped(p);
  const Mission m = mission({{0.2, 0.06, 0}}, {0.5});
  clipped.setMission(m, {0, 0, 0}, 0.0);
  unclipped.setMission(m, {0, 0, 0}, 0.0);
  const Command free = unclipped.update({0, 0, 0}, 0.0);
  EXPECT_EQ(free.state, State::kGoto);
  EXPECT_NEAR(free.kappa, std::atan2(0.06, 0.2) / 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(clipped.update({0, 0, 0}, 0.0).kappa, 0.5);
}

TEST(Fsm, AlignGoesStraightWhileTheWaypointIsInsideTheTightestTurn) {
  // Waypoint (0.1, 0.3), dtheta = 1.249 -> Align. The arc through it needs 2 * 0.3 / 0.1 = 6
  // rad/m (unclipped commands that); with R_min = 0.5 the tightest left turn circles (0, 0.5),
  // 0.2236 m from the waypoint, inside: kappa_max would orbit it, so clipped drives straight.
  Parameters p;
  p.min_turning_radius = 0.5;
  TrackController clipped(p);
  p.mode = Mode::kUnclippedP2P;
  TrackController unclipped(p);
  const Mission m = mission({{0.1, 0.3, 0}}, {0.5});
  clipped.setMission(m, {0, 0, 0}, 0.0);
  unclipped.setMission(m, {0, 0, 0}, 0.0);
  EXPECT_NEAR(unclipped.update({0, 0, 0}, 0.0).kappa, 6.0, 1e-12);
  const Command straight = clipped.update({0, 0, 0}, 0.0);
  EXPECT_EQ(straight.state, State::kAlign);
  EXPECT_EQ(straight.kappa, 0.0);
  EXPECT_GT(straight.v, 0.0);
  // 0.6 m further on the waypoint lies behind-left at (-0.5, 0.3), 0.539 m from the turn's
  // centre, outside it: the clipped law turns again, at kappa_max = 2 (law 2.60 / 0.58 = 4.46).
  EXPECT_DOUBLE_EQ(clipped.update({0.6, 0, 0}, 0.1).kappa, 2.0);
}

TEST(Fsm, PurePursuitCurvatureForAKnownGeometry) {
  // Path y = 0 from (0,0) to (10,0); robot at (0, 0.6) facing +x, L = 1: the lookahead circle
  // meets the path at x = sqrt(1 - 0.36) = 0.8, alpha = atan2(-0.6, 0.8), sin(alpha) = -0.6,
  // kappa = 2 * (-0.6) / 1 = -1.2.
  Parameters p;
  p.mode = Mode::kPurePursuit;
  p.lookahead_distance = 1.0;
  TrackController c(p);
  c.setMission(mission({{0, 0, 0}, {10, 0, 0}}, {0.5, 0.5}), {0, 0.6, 0}, 0.0);
  const Command cmd = c.update({0, 0.6, 0}, 0.0);
  EXPECT_NEAR(cmd.kappa, -1.2, 1e-12);
  EXPECT_NEAR(cmd.heading_error, std::atan2(-0.6, 0.8), 1e-12);
  EXPECT_NEAR(cmd.omega, cmd.v * -1.2, 1e-12);
}

TEST(Fsm, PurePursuitGoalBehindTurnsAtTwoOverL) {
  // Path ahead-left but the lookahead point straight behind-left (alpha = 3/4 pi): the law is
  // held at 2 / L = 2 rad/m instead of 2 sin(3/4 pi) / L = 1.41.
  Parameters p;
  p.mode = Mode::kPurePursuit;
  p.lookahead_distance = 1.0;
  TrackController c(p);
  c.setMission(mission({{-3, 3, 0}}, {0.5}), {0, 0, 0}, 0.0);
  const Command cmd = c.update({0, 0, 0}, 0.0);
  EXPECT_NEAR(cmd.kappa, 2.0, 1e-12);
  EXPECT_EQ(cmd.state, State::kAlign);
}

TEST(Fsm, ReachingAdvancesAndTheLastFinishes) {
  TrackController c;
  c.setMission(mission({{1, 0, 0}, {2, 0, 0}}, {0.5, 0.5}), {0, 0, 0}, 0.0);
  EXPECT_EQ(c.update({0, 0, 0}, 0.0).target_index, 0u);
  // 0.1 m from W0 (< reach 0.15): target advances to W1.
  const Command at_w0 = c.update({0.9, 0, 0}, 0.1);
  EXPECT_EQ(at_w0.target_index, 1u);
  EXPECT_GT(at_w0.v, 0.0);
  // 0.16 m from W1: not yet.
  EXPECT_EQ(c.update({1.84, 0, 0}, 0.2).state, State::kGoto);
  // Inside the reach radius of the last waypoint but short of it: still driving.
  EXPECT_EQ(c.update({1.9, 0, 0}, 0.3).state, State::kGoto);
  // Level with it (its closest approach): finished.
  const Command done = c.update({2.0, 0, 0}, 0.4);
  EXPECT_EQ(done.state, State::kFinished);
  EXPECT_EQ(done.v, 0.0);
  EXPECT_EQ(c.update({2.0, 0, 0}, 0.5).state, State::kFinished);
  EXPECT_FALSE(c.start().success);
}

TEST(Fsm, TheFinalApproachHoldsTheHeadingUntilTheLastWaypointIsAbeam) {
  // Last waypoint (2, 0); the robot enters its reach radius at (1.9, 0.05) heading +x: dtheta =
  // atan2(-0.05, 0.1) = -0.46 rad would be an Align turn of 2 |dy| / d^2 = 8 rad/m; instead
  // kappa = 0 and the robot drives on until x >= 2, passing the waypoint at 0.05 m.
  for (Mode mode : {Mode::kClippedP2P, Mode::kUnclippedP2P, Mode::kPurePursuit}) {
    Parameters p;
    p.mode = mode;
    TrackController c(p);
    c.setMission(mission({{0, 0, 0}, {2, 0, 0}}, {0.5, 0.5}), {0, 0, 0}, 0.0);
    c.update({0, 0, 0}, 0.0);
    const Command inside = c.update({1.9, 0.05, 0}, 0.1);
    EXPECT_NE(inside.state, State::kFinished) << toString(mode);
    EXPECT_EQ(inside.kappa, 0.0) << toString(mode);
    EXPECT_GT(inside.v, 0.0) << toString(mode);
    EXPECT_LT(inside.v, 0.2) << toString(mode);  // slowing to v_min = 0.15 at the goal
    // Leaving the reach radius before it is abeam does not restart the approach.
    const Command off = c.update({1.99, 0.16, 0}, 0.2);
    EXPECT_NE(off.state, State::kFinished) << toString(mode);
    EXPECT_EQ(off.kappa, 0.0) << toString(mode);
    EXPECT_EQ(c.update({2.001, 0.16, 0}, 0.3).state, State::kFinished) << toString(mode);
  }
}

TEST(Fsm, PauseHoldsForPauseDurationThenResumes) {
  TrackController c;  // pause_duration 2 s
  const Command arrive = arriveAtPause(c, 10.0);
  EXPECT_EQ(arrive.state, State::kPause);
  EXPECT_EQ(arrive.target_index, 1u);
  EXPECT_EQ(arrive.v, 0.0);
  EXPECT_EQ(c.update({1.95, 0, 0}, 11.9).state, State::kPause);
  const Command resumed = c.update({1.95, 0, 0}, 12.0);
  EXPECT_EQ(resumed.state, State::kGoto);
  EXPECT_EQ(resumed.target_index, 2u);
  EXPECT_GT(resumed.v, 0.0);
}

TEST(Fsm, PauseTimerRestartsIfTimeGoesBack) {
  TrackController c;
  arriveAtPause(c, 10.0);
  EXPECT_EQ(c.update({1.95, 0, 0}, 5.0).state, State::kPause);  // clock reset: timer from 5
  EXPECT_EQ(c.update({1.95, 0, 0}, 6.9).state, State::kPause);
  EXPECT_EQ(c.update({1.95, 0, 0}, 7.0).state, State::kGoto);
}

TEST(Fsm, StopDuringPauseIsQueuedAndRunsInThePause) {
  TrackController c;
  ASSERT_EQ(arriveAtPause(c, 0.0).state, State::kPause);
  const ServiceResult r = c.stop();
  EXPECT_TRUE(r.success);
  EXPECT_TRUE(contains(r.message, "queued"));
  EXPECT_EQ(c.state(), State::kPause);
  EXPECT_EQ(c.pendingCommands(), 1u);
  const Command cmd = c.update({1.95, 0, 0}, 0.1);
  EXPECT_EQ(cmd.state, State::kStopped);
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_EQ(c.pendingCommands(), 0u);
  // Long after the pause would have ended: still stopped.
  EXPECT_EQ(c.update({1.95, 0, 0}, 60.0).state, State::kStopped);
  // start continues with the next waypoint (the pause was served).
  EXPECT_TRUE(c.start().success);
  const Command go = c.update({1.95, 0, 0}, 60.1);
  EXPECT_EQ(go.target_index, 2u);
  EXPECT_GT(go.v, 0.0);
}

TEST(Fsm, StartDuringPauseEndsItEarly) {
  TrackController c;
  ASSERT_EQ(arriveAtPause(c, 0.0).state, State::kPause);
  EXPECT_TRUE(c.start().success);
  const Command cmd = c.update({1.95, 0, 0}, 0.1);  // 0.1 s < pause_duration
  EXPECT_EQ(cmd.state, State::kGoto);
  EXPECT_EQ(cmd.target_index, 2u);
}

TEST(Fsm, ResetDuringPauseIsQueued) {
  TrackController c;
  ASSERT_EQ(arriveAtPause(c, 0.0).state, State::kPause);
  EXPECT_TRUE(c.reset().success);
  EXPECT_TRUE(c.hasMission());
  EXPECT_EQ(c.update({1.95, 0, 0}, 0.1).state, State::kIdle);
  EXPECT_FALSE(c.hasMission());
}

TEST(Fsm, PendingQueueIsBounded) {
  TrackController c;
  ASSERT_EQ(arriveAtPause(c, 0.0).state, State::kPause);
  for (int k = 0; k < 8; ++k) EXPECT_TRUE(c.stop().success) << k;
  const ServiceResult full = c.stop();
  EXPECT_FALSE(full.success);
  EXPECT_TRUE(contains(full.message, "pending"));
}

TEST(Fsm, ReplaceMissionDuringPauseKeepsThePause) {
  // Paused at (2, 0) since t = 0; a new plan 2 -> 4 m arrives at t = 1: still paused until
  // t = 2 (pause_duration), then it drives to the first waypoint ahead of the robot.
  TrackController c;
  ASSERT_EQ(arriveAtPause(c, 0.0).state, State::kPause);
  c.replaceMission(mission({{2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, {0.5, 0.5, 0.5}), {1.95, 0, 0}, 1.0);
  EXPECT_EQ(c.update({1.95, 0, 0}, 1.5).state, State::kPause);
  const Command go = c.update({1.95, 0, 0}, 2.0);
  EXPECT_EQ(go.state, State::kGoto);
  EXPECT_EQ(go.target_index, 1u);  // W0 = (2, 0) is within reach, so W1 = (3, 0)
}

TEST(Fsm, StopWhileDrivingIsImmediateAndStartResumes) {
  TrackController c;
  c.setMission(mission({{5, 0, 0}}, {0.5}), {0, 0, 0}, 0.0);
  EXPECT_GT(c.update({0, 0, 0}, 0.0).v, 0.0);
  const ServiceResult r = c.stop();
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.message, "stopped");
  EXPECT_EQ(c.update({0.05, 0, 0}, 0.1).v, 0.0);
  EXPECT_TRUE(contains(c.stop().message, "already stopped"));
  EXPECT_TRUE(c.start().success);
  EXPECT_GT(c.update({0.05, 0, 0}, 0.2).v, 0.0);
  EXPECT_TRUE(contains(c.start().message, "already running"));
}

TEST(Fsm, StopHoldsLaterMissions) {
  TrackController c;
  EXPECT_TRUE(c.stop().success);
  c.setMission(mission({{5, 0, 0}}, {0.5}), {0, 0, 0}, 0.0);
  EXPECT_EQ(c.update({0, 0, 0}, 0.0).state, State::kStopped);
  EXPECT_TRUE(c.start().success);
  EXPECT_EQ(c.update({0, 0, 0}, 0.1).state, State::kGoto);
}

TEST(Fsm, AutostartOffWaitsForStart) {
  Parameters p;
  p.autostart = false;
  TrackController c(p);
  EXPECT_TRUE(c.isHeld());
  c.setMission(mission({{5, 0, 0}}, {0.5}), {0, 0, 0}, 0.0);
  EXPECT_EQ(c.update({0, 0, 0}, 0.0).v, 0.0);
  EXPECT_TRUE(c.start().success);
  EXPECT_GT(c.update({0, 0, 0}, 0.1).v, 0.0);
  // reset returns to the initial hold.
  EXPECT_TRUE(c.reset().success);
  EXPECT_TRUE(c.isHeld());
}

TEST(Fsm, ReplaceMissionContinuesFromTheFirstWaypointAhead) {
  // Driving along x; new plan 0..5 m at 1 m spacing while at (2.5, 0.1): nearest segment is
  // W2-W3, so the target is W3, not W0.
  TrackController c;
  c.setMission(mission({{5, 0, 0}}, {0.5}), {0, 0, 0}, 0.0);
  c.update({2.5, 0.1, 0}, 5.0);
  std::vector<Pose2D> poses;
  for (int i = 0; i <= 5; ++i) poses.push_back({double(i), 0, 0});
  c.replaceMission(Mission::fromPosesAndSpeeds(poses, std::vector<double>(6, 0.5)), {2.5, 0.1, 0},
                   5.1);
  EXPECT_EQ(c.targetIndex(), 3u);
  const Command cmd = c.update({2.5, 0.1, 0}, 5.2);
  EXPECT_EQ(cmd.target_index, 3u);
  EXPECT_EQ(cmd.state, State::kGoto);
}

TEST(Fsm, ResampledMissionIsDriven) {
  Parameters p;
  p.resample_spacing = 0.5;
  TrackController c(p);
  c.setMission(mission({{0, 0, 0}, {2, 0, 0}}, {0.5, 0.5}), {0, 0, 0}, 0.0);
  EXPECT_EQ(c.mission().size(), 5u);  // 3 inserted (see Resample tests)
}

TEST(Fsm, BadInputThrows) {
  TrackController c;
  EXPECT_THROW(c.update({std::nan(""), 0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(c.update({0, 0, 0}, std::nan("")), std::invalid_argument);
  EXPECT_THROW(c.setMission(mission({{1, 0, 0}}, {0.5}), {0, 0, 0}, INFINITY),
               std::invalid_argument);
  Parameters bad;
  bad.v_align = -1.0;
  EXPECT_THROW(TrackController{bad}, std::invalid_argument);
}

TEST(Fsm, UpdateIsDeterministic) {
  TrackController a;
  TrackController b;
  const Mission m = mission({{1, 1, 0}, {3, 0, 0}}, {0.5, 0.4});
  a.setMission(m, {0, 0, 0}, 0.0);
  b.setMission(m, {0, 0, 0}, 0.0);
  for (int k = 0; k < 20; ++k) {
    const Pose2D pose{0.1 * k, 0.05 * k, 0.02 * k};
    const Command ca = a.update(pose, 0.1 * k);
    const Command cb = b.update(pose, 0.1 * k);
    EXPECT_EQ(ca.v, cb.v);
    EXPECT_EQ(ca.kappa, cb.kappa);
    EXPECT_EQ(ca.state, cb.state);
  }
}

}  // namespace
}  // namespace orchard_nav::controller

namespace orchard_nav::controller {
namespace {

TEST(Fsm, SetSteeringSwitchesTheLawMidMission) {
  // Robot at the origin heading +x, waypoints along y = 1 (a left turn ahead). By hand:
  // clipped P2P towards W1 = (2, 1): dtheta = atan2(1, 2) = 0.4636 rad, d = sqrt(5) = 2.236 m,
  // law kappa = 0.4636 / 2.236 = 0.2073 rad/m. Pure Pursuit with L = 2: the lookahead point lies on
  // the route 2 m from the robot, alpha > 0, kappa = 2 sin(alpha) / 2 = sin(alpha).
  Parameters p;
  p.tangent_blending_radius = 0.0;
  TrackController c(p);
  c.setMission(Mission::fromPosesAndSpeeds({{0, 0, 0}, {2, 1, 0}, {4, 1, 0}}, {0.5, 0.5, 0.5}),
               {0, 0, 0}, 0.0);
  const Command p2p = c.update({0, 0, 0}, 0.1);
  // 0.4636 > heading_tolerance 0.4: Align, on the arc through W1, 2 * 1 / 5 = 0.4 > 0.2073.
  EXPECT_EQ(p2p.state, State::kAlign);
  EXPECT_NEAR(p2p.kappa, 0.4, 1e-9);
  c.setSteering(Mode::kPurePursuit, 2.0);
  EXPECT_EQ(c.parameters().mode, Mode::kPurePursuit);
  EXPECT_EQ(c.parameters().lookahead_distance, 2.0);
  const Command pp = c.update({0, 0, 0}, 0.2);
  EXPECT_NEAR(pp.kappa, std::sin(pp.heading_error), 1e-9);
  EXPECT_GT(pp.kappa, 0.0);
  // A bad lookahead changes nothing.
  EXPECT_THROW(c.setSteering(Mode::kClippedP2P, 0.0), std::invalid_argument);
  EXPECT_EQ(c.parameters().mode, Mode::kPurePursuit);
}

}  // namespace
}  // namespace orchard_nav::controller
