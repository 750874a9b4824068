// The curvature-constrained track controller ("Curvature-Constrained Motion Planning Method for
// Differential-Drive Mobile Robot Platforms", sec. 2.5, Algorithm 1; "the paper" below): a
// finite-state machine Align / Goto / Pause around the curvature law of control_law.hpp. Pure:
// update() depends only on its inputs and the controller's state; time is passed in, never read.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/controller/feasibility.hpp"
#include "orchard_nav/controller/mission.hpp"
#include "orchard_nav/controller/parameters.hpp"
#include "orchard_nav/controller/route.hpp"
#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::controller {

/// States of the finite-state machine.
enum class State {
  kIdle,      ///< no mission; zero command
  kStopped,   ///< a mission is held but not driven (stop(), or autostart off); zero command
  kAlign,     ///< heading error above tolerance: forward arc at v_align, never in place
  kGoto,      ///< heading within tolerance: speed from the profile, slowing to v_min near a stop
  kPause,     ///< at a zero-speed waypoint: zero command for pause_duration, pending commands run
  kFinished,  ///< the last waypoint was reached; zero command
};

/// Lower-case name of a state ("idle", "stopped", "align", "goto", "pause", "finished").
std::string toString(State state);

/// Output of one update().
struct Command {
  double v = 0.0;      ///< forward speed [m/s], >= 0 (the controller never reverses)
  double omega = 0.0;  ///< yaw rate [rad/s], omega = v kappa
  double kappa = 0.0;  ///< commanded curvature [rad/m]
  State state = State::kIdle;
  std::size_t target_index = 0;     ///< waypoint being driven to (the pause waypoint in Pause)
  double distance_to_target = 0.0;  ///< [m], 0 when not driving
  double heading_error = 0.0;       ///< dtheta (P2P) or alpha (Pure Pursuit) [rad]
};

/// Answer of a start/stop/reset request, as std_srvs/Trigger carries it.
struct ServiceResult {
  bool success = false;
  std::string message;
};

/// Waypoint follower for curvature-limited, forward-only robots.
///
/// Per cycle, in Align and Goto (P2P modes):
///   d = |W - p|, dtheta = wrap(atan2(W - p) - theta), kappa = dtheta / max(d, eps),
///   kappa <- clip(kappa, -kappa_max, kappa_max) (clipped_p2p only), omega = v kappa,
/// with W replaced by the tangent-blended aim point near intermediate waypoints (see
/// Parameters::tangent_blending_radius). In pure_pursuit, kappa = 2 sin(alpha) / L towards the
/// lookahead point on the polyline; for |alpha| > pi/2 (goal point behind, where sin falls
/// again) it is held at sign(alpha) 2 / L, the tightest turn the law commands.
///
/// In Align with align_on_arc (P2P modes), |kappa| is at least that of the forward arc through
/// the aim point, 2 |dy| / (dx^2 + dy^2) (eq. 12), and clipped_p2p drives straight while the
/// point lies inside its tightest turn (Parameters::align_on_arc).
///
/// Transitions: Goto -> Align when |dtheta| > heading_tolerance, Align -> Goto when within it.
/// A waypoint is reached when d < reach_radius (Pure Pursuit also counts a stop as reached once
/// the projection of the robot on the path has passed it, because the law cuts corners).
/// Reaching an intermediate waypoint advances the target; reaching a pause waypoint enters
/// Pause; the last waypoint enters Finished (no pause there): on entering reach_radius, or with
/// finish_abeam once inside it the heading is held until the waypoint is no longer ahead.
///
/// Service commands (start/stop/reset) act at once, except in Pause where, as in the paper, they
/// are queued and run at the next update() (still inside the pause: the robot is at rest).
class TrackController {
 public:
  /// @throws std::invalid_argument if `params.validate()` does.
  explicit TrackController(const Parameters& params = Parameters{});

  const Parameters& parameters() const { return params_; }

  /// Replaces any mission by `mission` (resampled if resample_spacing > 0), starting at its
  /// first waypoint. Pending commands run first. Drives at once unless held by stop() or
  /// autostart is off (then Stopped). Returns the feasibility report from `current_pose`.
  /// @throws std::invalid_argument if current_pose or now is not finite.
  FeasibilityReport setMission(const Mission& mission, const Pose2D& current_pose, double now);

  /// Replaces the mission by a new plan (a new /local_plan) without restarting it: the target
  /// becomes the first waypoint ahead of the robot (Route::firstWaypointAhead), the state and
  /// any running pause are kept. Same as setMission when no mission is active (Idle, Finished).
  /// @throws std::invalid_argument if current_pose or now is not finite.
  FeasibilityReport replaceMission(const Mission& mission, const Pose2D& current_pose, double now);

  /// Changes the steering law, the Pure Pursuit lookahead L and the P2P aim distance
  /// (Parameters::aim_distance, 0 = at the waypoint), from the next update() on (the node follows
  /// /local_plan and /waypoints with laws of their own). The route projection Pure Pursuit uses
  /// is kept up to date in every mode, so a switch mid-mission is safe.
  /// @throws std::invalid_argument (nothing changes) if lookahead_distance is not in (0, 100] or
  /// aim_distance not 0 or in [0.05, 100].
  void setSteering(Mode mode, double lookahead_distance, double aim_distance = 0.0);

  /// Replaces every parameter from the next update() on (live tuning between two cycles); the
  /// mission, its resampling, the FSM state and any running pause are kept. A lower max_speed
  /// caps the next command; v_nom and a raised max_speed shape the next mission's speed profile
  /// (the current one was capped when it was set).
  /// @throws std::invalid_argument (nothing changes) if `params.validate()` does.
  void setParameters(const Parameters& params);

  /// Releases a hold set by stop() or autostart off and drives the held mission.
  /// success = false with the reason when there is no mission to drive (Idle, Finished).
  ServiceResult start();

  /// Halts at once (zero command from the next update) and holds until start(); also holds
  /// missions that arrive later. A stop during a pause ends that pause, so start() continues
  /// with the next waypoint.
  ServiceResult stop();

  /// Clears the mission, the pending commands and the FSM (-> Idle); the hold returns to its
  /// initial value (held iff autostart is off).
  ServiceResult reset();

  /// One control cycle at time `now` [s] with the robot at `pose`.
  /// @pre pose and now finite; now non-decreasing (a pause restarts its timer if time goes back).
  /// @throws std::invalid_argument if pose or now is not finite.
  Command update(const Pose2D& pose, double now);

  State state() const { return state_; }
  bool hasMission() const { return route_.has_value(); }
  /// Whether stop() holds the controller (or autostart is off and start() not yet called).
  bool isHeld() const { return held_; }
  /// The mission as driven (after resampling). @pre hasMission().
  const Mission& mission() const { return route_->mission(); }
  std::size_t targetIndex() const { return target_; }
  /// The waypoint being driven to while in Align or Goto (for waypointsAlongArcLength's `keep`
  /// on the next plan); nullopt in any other state.
  std::optional<Vec2> drivenWaypoint() const;
  /// Commands queued during the current pause.
  std::size_t pendingCommands() const { return pending_.size(); }

 private:
  enum class Request { kStart, kStop, kReset };
  static constexpr std::size_t kMaxPending = 8;

  ServiceResult request(Request r);
  ServiceResult execute(Request r);
  void runPending();
  void loadRoute(const Mission& mission);
  void enterPause(std::size_t index, double now);
  void endPause();
  // Moves the target past reached waypoints; returns false if the FSM left Align/Goto.
  bool advance(const Pose2D& pose, double now);
  Command drive(const Pose2D& pose);
  Command idleCommand() const;
  // The distance of the goal point on the path when aiming along it (Parameters::aimsAlongPath).
  double aimLength() const {
    return params_.mode == Mode::kPurePursuit ? params_.lookahead_distance : params_.aim_distance;
  }

  Parameters params_;
  std::optional<Route> route_;
  State state_ = State::kIdle;
  bool held_ = false;
  std::size_t target_ = 0;
  bool final_approach_ = false;  // inside reach_radius of the last waypoint: finish when abeam
  std::size_t pause_index_ = 0;
  double pause_start_ = 0.0;
  PolylineProjection progress_;  // aiming along the path: last projection of the robot on it
  std::vector<Request> pending_;
};

}  // namespace orchard_nav::controller
