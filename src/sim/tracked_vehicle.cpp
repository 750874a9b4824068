#include "orchard_nav/sim/tracked_vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "validation.hpp"

namespace orchard_nav::sim {
namespace {

constexpr const char* kOwner = "TrackedVehicleParameters";
constexpr double kMaxSlip = 0.95;

// One lag-and-limit update of a velocity towards its command.
double lagged(double current, double command, double time_constant, double max_rate, double dt) {
  const double gain = time_constant > 0.0 ? 1.0 - std::exp(-dt / time_constant) : 1.0;
  const double change = std::clamp((command - current) * gain, -max_rate * dt, max_rate * dt);
  return current + change;
}

double finiteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

void TrackedVehicleParameters::validate() const {
  using detail::requireRange;
  requireRange(kOwner, "linear_time_constant", linear_time_constant, 0.0, 10.0,
               "a value in [0, 10] s");
  requireRange(kOwner, "angular_time_constant", angular_time_constant, 0.0, 10.0,
               "a value in [0, 10] s");
  detail::requirePositive(kOwner, "max_linear_acceleration", max_linear_acceleration);
  detail::requirePositive(kOwner, "max_angular_acceleration", max_angular_acceleration);
  detail::requirePositive(kOwner, "max_linear_speed", max_linear_speed);
  detail::requireNonNegative(kOwner, "max_reverse_speed", max_reverse_speed);
  detail::requirePositive(kOwner, "max_angular_speed", max_angular_speed);
  requireRange(kOwner, "longitudinal_slip", longitudinal_slip, 0.0, kMaxSlip,
               "a fraction in [0, 0.95]");
  requireRange(kOwner, "yaw_slip", yaw_slip, 0.0, kMaxSlip, "a fraction in [0, 0.95]");
  requireRange(kOwner, "slip_noise_stddev", slip_noise_stddev, 0.0, 0.5, "a value in [0, 0.5]");
  detail::requirePositive(kOwner, "slip_noise_correlation_time", slip_noise_correlation_time);
  requireRange(kOwner, "lateral_slip_gain", lateral_slip_gain, 0.0, 1.0, "a value in [0, 1] s");
  detail::requirePositive(kOwner, "length", length);
  detail::requirePositive(kOwner, "width", width);
  detail::requireFinite(kOwner, "footprint_offset_x", footprint_offset_x);
}

TrackedVehicle::TrackedVehicle(const TrackedVehicleParameters& parameters,
                               const Pose2D& initial_pose, std::uint64_t seed)
    : parameters_(parameters), rng_(seed) {
  parameters_.validate();
  reset(initial_pose);
}

void TrackedVehicle::reset(const Pose2D& pose) {
  if (!isFinite(pose)) {
    throw std::invalid_argument("TrackedVehicle: pose must be finite");
  }
  pose_ = pose;
  pose_.theta = wrapAngle(pose.theta);
  v_ = w_ = 0.0;
  twist_ = BodyTwist{};
}

void TrackedVehicle::step(const VelocityCommand& command, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("TrackedVehicle::step: dt must be finite and > 0");
  }
  const TrackedVehicleParameters& p = parameters_;
  const double v_cmd =
      std::clamp(finiteOrZero(command.linear), -p.max_reverse_speed, p.max_linear_speed);
  const double w_cmd =
      std::clamp(finiteOrZero(command.angular), -p.max_angular_speed, p.max_angular_speed);
  v_ = lagged(v_, v_cmd, p.linear_time_constant, p.max_linear_acceleration, dt);
  w_ = lagged(w_, w_cmd, p.angular_time_constant, p.max_angular_acceleration, dt);

  if (p.slip_noise_stddev > 0.0) {
    // Exact OU discretisation: x⁺ = x·ρ + σ·√(1 − ρ²)·N(0, 1), ρ = e^(−dt/τc).
    const double rho = std::exp(-dt / p.slip_noise_correlation_time);
    const double scale = p.slip_noise_stddev * std::sqrt(1.0 - rho * rho);
    std::normal_distribution<double> normal(0.0, 1.0);
    slip_noise_v_ = slip_noise_v_ * rho + scale * normal(rng_);
    slip_noise_w_ = slip_noise_w_ * rho + scale * normal(rng_);
  }
  const double s_v = std::clamp(p.longitudinal_slip + slip_noise_v_, 0.0, kMaxSlip);
  const double s_w = std::clamp(p.yaw_slip + slip_noise_w_, 0.0, kMaxSlip);
  twist_.vx = (1.0 - s_v) * v_;
  twist_.wz = (1.0 - s_w) * w_;
  twist_.vy = -p.lateral_slip_gain * twist_.vx * twist_.wz;

  // World velocity R(θ(t))·(vx, vy) with θ(t) = θ0 + ωt, integrated over [0, dt]:
  //   Δx = [vx·sin θ + vy·cos θ]/ω,  Δy = [−vx·cos θ + vy·sin θ]/ω  (from θ0 to θ1).
  const double th0 = pose_.theta;
  const double dth = twist_.wz * dt;
  if (std::abs(dth) > 1e-9) {
    const double th1 = th0 + dth;
    const double w = twist_.wz;
    pose_.x += (twist_.vx * (std::sin(th1) - std::sin(th0)) +
                twist_.vy * (std::cos(th1) - std::cos(th0))) /
               w;
    pose_.y += (-twist_.vx * (std::cos(th1) - std::cos(th0)) +
                twist_.vy * (std::sin(th1) - std::sin(th0))) /
               w;
  } else {
    const double thm = th0 + 0.5 * dth;
    pose_.x += (twist_.vx * std::cos(thm) - twist_.vy * std::sin(thm)) * dt;
    pose_.y += (twist_.vx * std::sin(thm) + twist_.vy * std::cos(thm)) * dt;
  }
  pose_.theta = wrapAngle(th0 + dth);
}

}  // namespace orchard_nav::sim
