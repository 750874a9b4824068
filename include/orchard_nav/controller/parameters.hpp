// Parameters of the curvature-constrained track controller (Krecht & Ballagi,
// "Curvature-Constrained Motion Planning Method for Differential-Drive Mobile Robot Platforms",
// Appl. Sci. 2026, 16, 322; "the paper" below). Defaults are the paper's Table 1 where it gives a
// value; the fields it does not give are marked "not in the paper" with the reason for the default.
#pragma once

#include <string>

namespace orchard_nav::controller {

/// Which steering law the controller uses. The finite-state machine is shared by all three.
enum class Mode {
  /// Proposed law (paper eq. 9-11): kappa = clip(dtheta / max(d, eps), -kappa_max, kappa_max).
  kClippedP2P,
  /// Baseline A (paper sec. 2.7.1): the same law without the clip.
  kUnclippedP2P,
  /// Baseline B (paper sec. 2.7.2): Pure Pursuit on the waypoint polyline, kappa = 2 sin(a) / L.
  kPurePursuit,
};

/// Parameter spelling of a mode: "clipped_p2p", "unclipped_p2p", "pure_pursuit".
std::string toString(Mode mode);

/// Parses the parameter spelling of a mode.
/// @throws std::invalid_argument naming the accepted spellings when `name` is none of them.
Mode modeFromString(const std::string& name);

/// Every tunable of the controller. Units are SI (m, s, rad). `validate()` checks each field.
struct Parameters {
  /// Control update rate [Hz], default 10 (Table 1), range (0, 1000]. The library takes time as
  /// an input and does not use this itself; the node runs its timer at this rate.
  double control_rate_hz = 10.0;

  /// Nominal speed v_nom [m/s], default 0.6 (Table 1), range (0, max_speed]. Used to approach a
  /// pause waypoint that has no moving predecessor, and for inserted points between two pauses.
  double v_nom = 0.6;

  /// Alignment speed v_align [m/s], default 0.25 (Table 1), range (0, max_speed]. Forward speed
  /// in Align (capped by the speed profile there, so Align is never faster than Goto).
  double v_align = 0.25;

  /// Minimum speed near a goal v_min [m/s], default 0.15 (Table 1), range (0, v_nom]. Goto slows
  /// linearly to this speed when approaching a stop (pause waypoint or the last waypoint).
  double v_min = 0.15;

  /// Speed cap [m/s], default 1.0, range [v_nom, 10]. Not in the paper: a safety bound so a
  /// malformed speed in a mission never reaches the chassis. Larger mission speeds are commanded
  /// at this value and listed in the feasibility report.
  double max_speed = 1.0;

  /// Waypoint reach radius eps_d [m], default 0.15 (Table 1), range (0, 10]. A waypoint is
  /// reached when the robot is closer than this.
  double reach_radius = 0.15;

  /// Heading tolerance eps_theta [rad], default 0.4 (Table 1), range (0, pi). Goto switches to
  /// Align when |dtheta| exceeds it, Align switches back to Goto when |dtheta| is within it.
  double heading_tolerance = 0.4;

  /// Distance regulariser eps [m], default 0.25 (Table 1), range (0, 10]. The curvature law
  /// divides by max(d, eps), so the gain stops growing inside eps.
  double distance_regularizer = 0.25;

  /// Minimum turning radius R_min [m], default 0.10 (Table 1), range (0, 1000].
  /// kappa_max = 1 / R_min (10 rad/m by default).
  double min_turning_radius = 0.10;

  /// Tangent blending radius [m], default 0.8 (Table 1), range [0, 100], 0 disables. The paper
  /// names this value but not its equation; this library uses it as follows (P2P modes only).
  /// Inside this radius of an intermediate waypoint W_i (not a pause and not the last), while
  /// the heading error to W_i itself is within heading_tolerance (Goto), the aim point slides
  /// back along the path tangent t_i at W_i:
  ///   w = 1 - d / r_b,  A = W_i - (w d / 2) t_i,
  /// and dtheta, d in the curvature law are taken to A instead of W_i. A coincides with W_i at
  /// d = r_b and again at d -> 0, so the waypoint is still reached, but the robot arrives
  /// turned towards t_i (the bisector of the incoming and outgoing segments) instead of along
  /// the incoming segment, which halves the heading step at the switch to W_{i+1}.
  double tangent_blending_radius = 0.8;

  /// Align on the arc, default true; false is the paper's law alone. Not in the paper (its
  /// Align is "a curvature-bounded forward arc", its law kappa = dtheta / max(d, eps)). When
  /// true, in Align (P2P modes) the curvature is at least that of the forward arc through the
  /// aim point (eq. 12), kappa_arc = 2 dy / (dx^2 + dy^2) = 2 sin(dtheta) / d, which the law
  /// falls short of for |dtheta| < 1.9 rad; and, clipped, it is 0 (straight ahead) while the
  /// point lies inside the tightest turn (controller::insideTightestTurn() > 0), where no arc
  /// within kappa_max reaches it. Without it the law circled zig-zag corners for ever at
  /// kappa_max 2.5 rad/m (docs/metrics.md).
  bool align_on_arc = true;

  /// Finish abeam of the last waypoint, default true; false finishes on entering reach_radius.
  /// Not in the paper, which gives only eps_d = 0.15 m, but its 2-6 mm errors on straight runs
  /// cannot come from a robot that stops up to 0.15 m short of the last waypoint. When true,
  /// inside reach_radius of the last waypoint the heading is held (kappa = 0) until the waypoint
  /// is no longer ahead (its closest approach on that straight pass), then Finished.
  bool finish_abeam = true;

  /// Slow-down distance [m], default 1.0, range [0, 100], 0 disables. Not in the paper (it
  /// says only "slowing to v_min near the goal"): within this path length of the next stop the
  /// Goto speed falls linearly from the profile speed to v_min.
  double goal_slowdown_distance = 1.0;

  /// Pause duration [s], default 2.0, range [0, 3600]. Not in the paper ("a parameterized
  /// delay"): time spent in Pause at a zero-speed waypoint before resuming.
  double pause_duration = 2.0;

  /// Pure Pursuit lookahead distance L [m], default 1.0, range (0, 100]. Not in the paper; used
  /// only in pure_pursuit mode.
  double lookahead_distance = 1.0;

  /// P2P aim distance L_a [m], default 0 (the paper's: the law aims at the next waypoint),
  /// range 0 or [0.05, 100]. Not in the paper. When > 0 the P2P laws aim at the point at
  /// distance L_a on the path ahead of the robot's projection (the Pure Pursuit goal point),
  /// kappa = clip(dtheta / max(L_a, eps), +-kappa_max), and progress along the path is the
  /// projection, as in Pure Pursuit. On an arc of curvature k the goal point lies at
  /// dtheta = k L_a / 2, so the law commands k / 2 at any L_a (Pure Pursuit's 2 sin(dtheta) / L
  /// is k); on a lateral offset e its gain is e / L_a^2, Pure Pursuit's 2 e / L^2 at
  /// L = sqrt(2) L_a; the missing k / 2 is made up by an offset of about k L_a^2 / 2.
  /// For following a dense, continuously replanned trajectory (/local_plan), where a waypoint
  /// 0.1 m ahead leaves dtheta to tracking noise (docs/planner_extensions.md).
  double aim_distance = 0.0;

  /// Steering law, default clipped_p2p.
  Mode mode = Mode::kClippedP2P;

  /// Waypoint resampling spacing s [m], default 0 (off), range 0 or [0.01, 100]. When > 0 every
  /// mission is densified with resample() before it is driven (paper sec. 2.3).
  double resample_spacing = 0.0;

  /// Whether a mission drives as soon as it is set (default true, docs/design.md section 5). When
  /// false a mission waits in Stopped until start().
  bool autostart = true;

  /// Whether the law aims along the path (Pure Pursuit, or P2P with aim_distance > 0) rather
  /// than at the next waypoint.
  bool aimsAlongPath() const { return mode == Mode::kPurePursuit || aim_distance > 0.0; }

  /// kappa_max = 1 / R_min [rad/m].
  double maxCurvature() const { return 1.0 / min_turning_radius; }

  /// Checks every row of parameterSchema() (controller/parameter_schema.hpp) and the cross-field
  /// rules v_align <= max_speed, v_min <= v_nom <= max_speed.
  /// @throws parameters::ParameterValueError (a std::invalid_argument) naming the first
  /// offending parameter by its ROS name (control_rate_hz is `rate_hz`) and what was expected.
  void validate() const;
};

}  // namespace orchard_nav::controller
