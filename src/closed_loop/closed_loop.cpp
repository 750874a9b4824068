#include "orchard_nav/closed_loop/closed_loop.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "orchard_nav/controller/mission.hpp"
#include "orchard_nav/controller/plan_waypoints.hpp"
#include "orchard_nav/controller/track_controller.hpp"
#include "orchard_nav/perception/obstacle_pipeline.hpp"
#include "orchard_nav/perception/pose_buffer.hpp"
#include "orchard_nav/planner/local_planner.hpp"

namespace orchard_nav::closed_loop {
namespace {

/// Failure reasons kept in ClosedLoopResult::planner_failures.
constexpr std::size_t kMaxFailuresKept = 20;

std::int64_t toNs(double seconds) { return static_cast<std::int64_t>(std::llround(seconds * 1e9)); }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("closed loop config: " + what);
}

/// The odometry the nodes see: the measured planar pose (as orchard_nav_sim publishes /odom).
perception::StampedPose stampedPose(const sim::LocalisationMeasurement& m) {
  perception::StampedPose p;
  p.stamp_ns = toNs(m.stamp);
  p.position = Eigen::Vector3d(m.pose.x, m.pose.y, 0.0);
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(m.pose.theta, Eigen::Vector3d::UnitZ()));
  return p;
}

bool nearEnd(const Pose2D& pose, const std::vector<Eigen::Vector2d>& path, double tolerance) {
  return (Eigen::Vector2d(pose.x, pose.y) - path.back()).norm() <= tolerance;
}

}  // namespace

const char* toString(TrialEnd end) {
  switch (end) {
    case TrialEnd::kGoal:
      return "goal";
    case TrialEnd::kTimeout:
      return "timeout";
    case TrialEnd::kCollision:
      return "collision";
  }
  return "unknown";
}

void ClosedLoopConfig::validate() const {
  require(task_path.size() >= 2, "task_path needs at least 2 points");
  for (const auto& q : task_path) require(q.allFinite(), "task_path has a non-finite point");
  require(std::isfinite(planner_period) && planner_period > 0.0, "planner_period must be > 0");
  require(std::isfinite(local_plan_spacing) &&
              (local_plan_spacing == 0.0 || local_plan_spacing >= 0.05),
          "local_plan_spacing must be 0 or >= 0.05");
  require(std::isfinite(controller_period) && controller_period > 0.0,
          "controller_period must be > 0");
  require(std::isfinite(timeout) && timeout > 0.0, "timeout must be > 0");
  require(std::isfinite(goal_tolerance) && goal_tolerance > 0.0, "goal_tolerance must be > 0");
  sim.validate();
  perception.validate();
  planner.validate();
  controller.validate();
}

ClosedLoopResult runClosedLoop(const ClosedLoopConfig& config, const ProgressCallback& progress) {
  config.validate();
  sim::Simulator simulator(sim::World(config.world, config.world_seed), config.sim, config.seed);
  perception::ObstaclePipeline pipeline(config.perception);
  perception::PoseBuffer poses;
  planner::LocalPlanner planner(config.planner);
  controller::TrackController controller(config.controller);

  ClosedLoopResult result;
  std::optional<sim::LocalisationMeasurement> odom;
  std::vector<Eigen::Vector3f> obstacles;
  bool have_cloud = false;
  sim::VelocityCommand command;
  const double dt = config.sim.physics_dt;
  double next_plan = 0.0;
  double next_control = 0.0;

  auto plan = [&](double now) {
    if (!odom || !have_cloud) return;
    planner::PlanningRequest request;
    request.pose = odom->pose;
    request.speed = odom->twist.vx;
    request.time = odom->stamp;
    request.path = config.task_path;
    const planner::PlanningResult r = planner.plan(request);
    const std::string status = planner::toString(r.status);
    ++result.planner_status_counts[status];
    if (!r.ok() && result.planner_failures.size() < kMaxFailuresKept) {
      std::ostringstream os;
      os << "t = " << now << " s: " << status << ": " << r.reason;
      result.planner_failures.push_back(os.str());
    }
    std::vector<controller::TimedPose> timed;
    timed.reserve(r.samples.size());
    for (const auto& s : r.samples) timed.push_back({Pose2D{s.x, s.y, s.theta}, s.t});
    if (timed.empty()) return;
    controller::Mission mission = controller::missionFromTimedPath(timed);
    if (config.controller.mode != controller::Mode::kPurePursuit && config.local_plan_spacing > 0.0)
      mission = controller::waypointsAlongArcLength(mission, config.local_plan_spacing,
                                                    controller.drivenWaypoint(),
                                                    config.controller.reach_radius);
    controller.replaceMission(mission, odom->pose, now);
    if (!config.control_on_plan) return;
    // As the node with control_on_plan: a new plan is acted on at once.
    const controller::Command c = controller.update(odom->pose, now);
    command = {c.v, c.omega};
  };

  auto record = [&]() {
    const Pose2D& p = simulator.truePose();
    result.ground_truth.push_back(
        {simulator.time(), p.x, p.y, p.theta, simulator.trueTwist().vx, simulator.trueTwist().wz});
  };
  record();

  while (simulator.time() < config.timeout) {
    simulator.step(command, dt);
    const double now = simulator.time();
    record();
    if (simulator.firstCollision()) {
      result.end = TrialEnd::kCollision;
      break;
    }
    if (auto m = simulator.takeMeasurement()) {
      poses.insert(stampedPose(*m));
      odom = *m;
    }
    bool new_cloud = false;
    if (auto scan = simulator.scan()) {
      const perception::ProcessResult out = pipeline.process(scan->cloud, poses);
      if (out.ok() && odom) {
        // As the planner node: fused from the sensor origin at the latest odometry pose.
        obstacles.clear();
        obstacles.reserve(out.points.size());
        for (const auto& q : out.points) obstacles.emplace_back(q.x, q.y, q.z);
        planner.updateMap(obstacles, config.planner.sensorOrigin(odom->pose));
        have_cloud = true;
        new_cloud = true;
      } else if (!out.ok()) {
        ++result.perception_failures;
      }
    }
    if (new_cloud || now + 1e-9 >= next_plan) {
      plan(now);
      next_plan = now + config.planner_period;
    }
    if (now + 1e-9 >= next_control) {
      next_control += config.controller_period;
      if (odom && controller.hasMission()) {
        const controller::Command c = controller.update(odom->pose, now);
        command = {c.v, c.omega};
      } else {
        command = {};
      }
      if (progress) progress(now);
    }
    if (nearEnd(simulator.truePose(), config.task_path, config.goal_tolerance)) {
      result.end = TrialEnd::kGoal;
      break;
    }
  }
  result.end_time = simulator.time();
  return result;
}

}  // namespace orchard_nav::closed_loop
