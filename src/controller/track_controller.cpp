#include "orchard_nav/controller/track_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "orchard_nav/controller/control_law.hpp"

namespace orchard_nav::controller {
namespace {

void requireFinite(const Pose2D& pose, double now, const char* where) {
  if (!isFinite(pose) || !std::isfinite(now)) {
    throw std::invalid_argument(std::string("TrackController::") + where +
                                ": pose and time must be finite");
  }
}

double dist(Vec2 a, const Pose2D& p) { return std::hypot(a.x - p.x, a.y - p.y); }

// Whether `a` lies in front of the robot's lateral axis; it stops being so at the closest
// approach of a straight pass.
bool isAhead(Vec2 a, const Pose2D& p) {
  return (a.x - p.x) * std::cos(p.theta) + (a.y - p.y) * std::sin(p.theta) > 0.0;
}

}  // namespace

std::string toString(State state) {
  switch (state) {
    case State::kIdle:
      return "idle";
    case State::kStopped:
      return "stopped";
    case State::kAlign:
      return "align";
    case State::kGoto:
      return "goto";
    case State::kPause:
      return "pause";
    case State::kFinished:
      return "finished";
  }
  return "unknown";
}

TrackController::TrackController(const Parameters& params) : params_(params) {
  params_.validate();
  held_ = !params_.autostart;
}

void TrackController::loadRoute(const Mission& mission) {
  Mission driven = params_.resample_spacing > 0.0
                       ? resample(mission, params_.resample_spacing, params_.v_nom)
                       : mission;
  route_.emplace(std::move(driven), params_.v_nom, params_.max_speed);
}

FeasibilityReport TrackController::setMission(const Mission& mission, const Pose2D& current_pose,
                                              double now) {
  requireFinite(current_pose, now, "setMission");
  runPending();
  loadRoute(mission);
  target_ = 0;
  final_approach_ = false;
  progress_ = route_->project({current_pose.x, current_pose.y}, 0, 0, 0.0);
  state_ = held_ ? State::kStopped : State::kAlign;
  return checkFeasibility(route_->mission(), target_, current_pose, params_.min_turning_radius,
                          params_.reach_radius, params_.max_speed);
}

FeasibilityReport TrackController::replaceMission(const Mission& mission,
                                                  const Pose2D& current_pose, double now) {
  requireFinite(current_pose, now, "replaceMission");
  if (!route_ || state_ == State::kIdle || state_ == State::kFinished) {
    return setMission(mission, current_pose, now);
  }
  loadRoute(mission);
  const Vec2 here{current_pose.x, current_pose.y};
  target_ = route_->firstWaypointAhead(here);
  final_approach_ = false;
  const std::size_t from_segment = target_ > 0 ? target_ - 1 : 0;
  progress_ = route_->project(here, from_segment, std::min(target_, route_->size() - 1),
                              route_->arcLength(target_));
  return checkFeasibility(route_->mission(), target_, current_pose, params_.min_turning_radius,
                          params_.reach_radius, params_.max_speed);
}

void TrackController::setSteering(Mode mode, double lookahead_distance, double aim_distance) {
  Parameters changed = params_;
  changed.mode = mode;
  changed.lookahead_distance = lookahead_distance;
  changed.aim_distance = aim_distance;
  changed.validate();
  params_ = changed;
}

void TrackController::setParameters(const Parameters& params) {
  params.validate();
  params_ = params;
}

std::optional<Vec2> TrackController::drivenWaypoint() const {
  if (!route_ || (state_ != State::kAlign && state_ != State::kGoto)) return std::nullopt;
  return route_->position(target_);
}

ServiceResult TrackController::start() { return request(Request::kStart); }
ServiceResult TrackController::stop() { return request(Request::kStop); }
ServiceResult TrackController::reset() { return request(Request::kReset); }

ServiceResult TrackController::request(Request r) {
  if (state_ != State::kPause) return execute(r);
  if (pending_.size() >= kMaxPending) {
    return {false,
            "rejected: " + std::to_string(kMaxPending) + " commands already pending in this pause"};
  }
  pending_.push_back(r);
  const char* name = r == Request::kStart ? "start" : r == Request::kStop ? "stop" : "reset";
  return {true, std::string(name) + " queued: runs during the current pause (next update)"};
}

void TrackController::runPending() {
  // Copied first: executing a reset clears pending_.
  const std::vector<Request> queue = std::move(pending_);
  pending_.clear();
  for (Request r : queue) execute(r);
}

ServiceResult TrackController::execute(Request r) {
  switch (r) {
    case Request::kStart: {
      held_ = false;
      switch (state_) {
        case State::kIdle:
          return {false, "no mission to start"};
        case State::kFinished:
          return {false, "mission already finished; send a new mission"};
        case State::kStopped:
          state_ = State::kAlign;
          return {true, "started"};
        case State::kPause:
          endPause();
          return {true, "pause ended early; resuming"};
        case State::kAlign:
        case State::kGoto:
          return {true, "already running"};
      }
      break;
    }
    case Request::kStop: {
      held_ = true;
      switch (state_) {
        case State::kIdle:
          return {true, "no mission; new missions will wait for start"};
        case State::kFinished:
          return {true, "mission already finished; new missions will wait for start"};
        case State::kStopped:
          return {true, "already stopped"};
        case State::kPause:
          endPause();
          state_ = State::kStopped;
          return {true, "stopped during pause; start continues with the next waypoint"};
        case State::kAlign:
        case State::kGoto:
          state_ = State::kStopped;
          return {true, "stopped"};
      }
      break;
    }
    case Request::kReset:
      route_.reset();
      pending_.clear();
      target_ = 0;
      final_approach_ = false;
      state_ = State::kIdle;
      held_ = !params_.autostart;
      return {true, "mission and state machine cleared"};
  }
  return {false, "unknown request"};
}

void TrackController::enterPause(std::size_t index, double now) {
  state_ = State::kPause;
  pause_index_ = index;
  pause_start_ = now;
  // The last waypoint never pauses (it finishes), so index + 1 exists.
  target_ = index + 1;
  // Pure Pursuit resumes from the pause waypoint (no segment searched: the result is W_index).
  progress_ = route_->project(route_->position(index), index, index, route_->arcLength(index));
}

void TrackController::endPause() {
  if (state_ == State::kPause) state_ = State::kAlign;
}

Command TrackController::idleCommand() const {
  Command c;
  c.state = state_;
  c.target_index = state_ == State::kPause ? pause_index_ : target_;
  return c;
}

Command TrackController::update(const Pose2D& pose, double now) {
  requireFinite(pose, now, "update");
  if (state_ == State::kPause) {
    runPending();
    if (state_ == State::kPause) {
      if (now < pause_start_) pause_start_ = now;
      if (now - pause_start_ < params_.pause_duration) return idleCommand();
      endPause();
    }
  }
  if (state_ != State::kAlign && state_ != State::kGoto) return idleCommand();
  if (!advance(pose, now)) return idleCommand();
  return drive(pose);
}

bool TrackController::advance(const Pose2D& pose, double now) {
  const Route& route = *route_;
  auto arrive = [&](std::size_t stop) {
    if (stop + 1 == route.size()) {
      target_ = stop;
      state_ = State::kFinished;
    } else {
      enterPause(stop, now);
    }
    return false;
  };

  const std::size_t last = route.size() - 1;
  if (!params_.aimsAlongPath()) {
    while (dist(route.position(target_), pose) < params_.reach_radius) {
      if (target_ == last && params_.finish_abeam) {
        final_approach_ = true;
        break;
      }
      if (route.isStop(target_)) return arrive(target_);
      ++target_;
    }
    if (final_approach_ && !isAhead(route.position(last), pose)) return arrive(last);
    return true;
  }

  // Aiming along the path: progress is the projection of the robot on the path up to the next
  // stop.
  const std::size_t stop = route.nextStop(target_);
  const double window = progress_.arc + 2.0 * aimLength() + params_.reach_radius;
  const Vec2 here{pose.x, pose.y};
  progress_ = route.project(here, progress_.segment, stop, window);
  const Vec2 w = route.position(stop);
  bool passed = false;
  if (stop > 0 && progress_.segment + 1 == stop && progress_.t >= 1.0) {
    const Vec2 last_dir{w.x - route.position(stop - 1).x, w.y - route.position(stop - 1).y};
    passed = (here.x - w.x) * last_dir.x + (here.y - w.y) * last_dir.y >= 0.0;
  }
  if (stop == last && params_.finish_abeam && (dist(w, pose) < params_.reach_radius || passed)) {
    final_approach_ = true;
  }
  if (final_approach_ && (passed || !isAhead(w, pose))) return arrive(stop);
  if (!final_approach_ && (dist(w, pose) < params_.reach_radius || passed)) return arrive(stop);
  target_ = std::min(stop, std::max(target_, progress_.segment + 1));
  return true;
}

Command TrackController::drive(const Pose2D& pose) {
  const Route& route = *route_;
  const Vec2 target = route.position(target_);
  const double d = dist(target, pose);

  double heading_error = 0.0;
  double kappa = 0.0;
  double remaining = 0.0;  // path length to the next stop [m]
  if (params_.aimsAlongPath()) {
    const std::size_t stop = route.nextStop(target_);
    const Vec2 goal = route.lookaheadPoint(progress_, stop, {pose.x, pose.y}, aimLength());
    heading_error = headingError(pose, goal.x, goal.y);
    if (params_.mode == Mode::kPurePursuit) {
      const double alpha = std::abs(heading_error) <= M_PI / 2.0
                               ? heading_error
                               : std::copysign(M_PI / 2.0, heading_error);
      kappa = purePursuitCurvature(alpha, params_.lookahead_distance);
    } else {
      kappa = p2pCurvature(heading_error, dist(goal, pose), params_.distance_regularizer);
      if (params_.mode == Mode::kClippedP2P) kappa = clipCurvature(kappa, params_.maxCurvature());
    }
    remaining = std::max(route.arcLength(stop) - progress_.arc, 0.0);
  } else {
    Vec2 aim = target;
    const double rb = params_.tangent_blending_radius;
    // Blending only while heading for W itself (Goto): an aim point that moves with d gave the
    // Align arc below a moving target, and at kappa_max 2.5 the robot circled it (zig-zag 0.5 m).
    const bool heading_for_target =
        std::abs(headingError(pose, target.x, target.y)) <= params_.heading_tolerance;
    if (rb > 0.0 && d < rb && heading_for_target && !route.isStop(target_)) {
      const double w = 1.0 - d / rb;
      const Vec2 t = route.tangent(target_);
      aim = {target.x - 0.5 * w * d * t.x, target.y - 0.5 * w * d * t.y};
    }
    heading_error = headingError(pose, aim.x, aim.y);
    kappa = p2pCurvature(heading_error, dist(aim, pose), params_.distance_regularizer);
    const bool aligning = params_.align_on_arc && !final_approach_ &&
                          std::abs(heading_error) > params_.heading_tolerance;
    const RobotFramePoint aim_local = toRobotFrame(pose, aim.x, aim.y);
    // Align turns on at least the forward arc through the aim point (eq. 12): for
    // |dtheta| < 1.9 rad the law's dtheta / d is below that arc's 2 sin(dtheta) / d, so the
    // robot passes outside the point and, with the clip, can circle it for ever.
    if (aligning) {
      kappa =
          std::copysign(std::max(std::abs(kappa),
                                 std::abs(arcCurvature(aim_local, params_.distance_regularizer))),
                        kappa);
    }
    if (params_.mode == Mode::kClippedP2P) {
      kappa = clipCurvature(kappa, params_.maxCurvature());
      // Inside the tightest turn no arc within kappa_max reaches the point: straight ahead until
      // it is outside, then the arc above (a Dubins-like loop instead of an endless orbit).
      if (aligning && insideTightestTurn(aim_local, params_.min_turning_radius) > 0.0) kappa = 0.0;
    }
    remaining = d + route.remainingToStop(target_);
  }

  if (final_approach_) {
    // Inside reach_radius of the last waypoint: hold the heading until it is abeam, the closest
    // approach of a straight pass (d |sin(dtheta)| at entry). Steering there would chase a
    // bearing that swings to +-pi/2 and end the run on a curvature spike.
    kappa = 0.0;
  } else if (state_ == State::kGoto && std::abs(heading_error) > params_.heading_tolerance) {
    state_ = State::kAlign;
  } else if (state_ == State::kAlign && std::abs(heading_error) <= params_.heading_tolerance) {
    state_ = State::kGoto;
  }

  // The route capped its speeds at max_speed when it was loaded; a cap lowered since then by
  // setParameters() applies from this cycle on.
  const double v_profile = std::min(route.approachSpeed(target_), params_.max_speed);
  double v = v_profile;
  if (params_.goal_slowdown_distance > 0.0 && v_profile > params_.v_min) {
    const double ratio = std::min(remaining / params_.goal_slowdown_distance, 1.0);
    v = params_.v_min + (v_profile - params_.v_min) * ratio;
  }
  if (state_ == State::kAlign) v = std::min(v, params_.v_align);

  Command c;
  c.v = v;
  c.kappa = kappa;
  c.omega = v * kappa;
  c.state = state_;
  c.target_index = target_;
  c.distance_to_target = d;
  c.heading_error = heading_error;
  return c;
}

}  // namespace orchard_nav::controller
