// Inputs and outputs of LocalPlanner::plan(): plain data, no middleware types, so a thin node can
// fill them from nav_msgs/Odometry, nav_msgs/Path and sensor_msgs/PointCloud2 and publish the
// result as /local_plan and /guide_path.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner {

struct PlanningRequest {
  /// Robot pose in the planning frame (`odom`).
  Pose2D pose;
  /// Forward speed [m/s]; negative values are treated as 0 (the planner plans forward only).
  double speed = 0.0;
  /// Time of the robot state [s] (e.g. the odometry stamp); output samples are stamped from it.
  double time = 0.0;
  /// Task path, >= 2 points, in the planning frame.
  std::vector<Eigen::Vector2d> path;
  /// Speed at each path point [m/s], or empty to use Parameters::nominal_speed everywhere. Values
  /// are clamped to [0.1, max_speed] (a 0 "pause here" is the controller's business).
  std::vector<double> path_speeds;
  /// Obstacle points in the planning frame; z is ignored (the cloud is projected to the plane).
  std::vector<Eigen::Vector3f> obstacle_points;
  /// Further obstacle points already in the plane (used together with obstacle_points).
  std::vector<Eigen::Vector2d> obstacle_points_2d;
};

enum class PlanStatus {
  kSuccess,              ///< collision-free trajectory
  kGoalReached,          ///< the end of the task path is reached: stopping trajectory
  kBlocked,              ///< no collision-free guiding path: stopping trajectory
  kCollisionUnresolved,  ///< still colliding after the retries: stopping trajectory
  kCollisionAhead,       ///< still colliding after the retries, but farther than the robot needs
                         ///< to brake: the collision-free part of the curve, braking to rest
                         ///< before the collision (the next cycles usually resolve it, with the
                         ///< obstacle closer and better seen)
  kStartInCollision,     ///< the robot is within the circumscribed radius r (+ tolerance) of an
                         ///< obstacle, i.e. it may touch it: stopping trajectory (between r
                         ///< and d_safe the planner escapes instead, LocalPlanner step 0)
  kInvalidInput,         ///< the request was refused; samples hold a stop at the given pose if
                         ///< the pose is finite, else nothing
};

/// Short name of a status ("success", "blocked", ...).
const char* toString(PlanStatus status);

/// One output sample of the trajectory (nav_msgs/Path pose + stamp; v = ds/dt).
struct TrajectorySample {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< heading of the velocity [rad]
  double t = 0.0;      ///< planned time [s] (request.time + time along the trajectory)
  double v = 0.0;      ///< planned speed [m/s]
};

struct PlanStats {
  double front_end_time = 0.0;     ///< [s] reference, k-d tree, OctoMap, A*, anchors, post-checks
  double optimization_time = 0.0;  ///< [s] all L-BFGS solves of the cycle
  double total_time = 0.0;         ///< [s] the whole plan() call
  int iterations = 0;              ///< L-BFGS iterations, summed over retries
  int evaluations = 0;             ///< cost/gradient evaluations, summed over retries
  int retries = 0;                 ///< optimisations after the first one
  int colliding_points = 0;        ///< control points that received an anchor
  int astar_expansions = 0;        ///< A* nodes expanded
  int astar_searches = 0;          ///< A* searches run
  int guides_reused = 0;           ///< runs that kept the previous cycle's guide (no A*)
  int obstacle_points = 0;         ///< obstacle points inside the local window
  bool hot_started = false;        ///< initial guess was the previous solution
  bool started_on_previous_plan = false;  ///< start state was the previous plan's at now
  /// Clearance the plan had to keep until it is d_safe from every obstacle [m]: d_safe, or less
  /// when the start was already inside d_safe (escape, LocalPlanner step 0).
  double start_clearance = 0.0;
};

struct PlanningResult {
  PlanStatus status = PlanStatus::kInvalidInput;
  /// Human-readable reason for any status but kSuccess.
  std::string reason;
  /// Timed samples at output_spacing (a stopping trajectory unless kSuccess).
  std::vector<TrajectorySample> samples;
  /// Guiding path tau: the initial control polygon with every colliding run replaced by its
  /// A* path (equal to the initial polygon when nothing collides).
  std::vector<Eigen::Vector2d> guide_path;
  /// The optimised B-spline in the planning frame, its t = 0 at request.time (kSuccess only).
  std::optional<UniformBSpline> trajectory;
  PlanStats stats;

  bool ok() const { return status == PlanStatus::kSuccess; }
};

}  // namespace orchard_nav::planner
