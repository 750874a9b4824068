#include "orchard_nav/sim/localisation.hpp"

#include <cmath>
#include <stdexcept>

#include "validation.hpp"

namespace orchard_nav::sim {
namespace {
constexpr const char* kOwner = "LocalisationParameters";
}  // namespace

void LocalisationParameters::validate() const {
  using detail::requireRange;
  requireRange(kOwner, "position_stddev", position_stddev, 0.0, 10.0, "a value in [0, 10] m");
  requireRange(kOwner, "position_bias_stddev", position_bias_stddev, 0.0, 10.0,
               "a value in [0, 10] m");
  detail::requirePositive(kOwner, "position_bias_correlation_time", position_bias_correlation_time);
  requireRange(kOwner, "yaw_stddev", yaw_stddev, 0.0, 1.0, "a value in [0, 1] rad");
  requireRange(kOwner, "linear_velocity_stddev", linear_velocity_stddev, 0.0, 10.0,
               "a value in [0, 10] m/s");
  requireRange(kOwner, "angular_velocity_stddev", angular_velocity_stddev, 0.0, 10.0,
               "a value in [0, 10] rad/s");
}

LocalisationParameters localisationProfile(LocalisationProfile profile) {
  LocalisationParameters p;
  if (profile == LocalisationProfile::kRtk) {
    p.position_stddev = 0.002;
    p.position_bias_stddev = 0.005;
    p.position_bias_correlation_time = 60.0;
    p.yaw_stddev = 0.002;
    p.linear_velocity_stddev = 0.005;
    p.angular_velocity_stddev = 0.002;
  }
  return p;
}

std::string toString(LocalisationProfile profile) {
  return profile == LocalisationProfile::kRtk ? "rtk" : "gnss";
}

LocalisationProfile localisationProfileFromString(const std::string& name) {
  if (name == "gnss") return LocalisationProfile::kGnss;
  if (name == "rtk") return LocalisationProfile::kRtk;
  throw std::invalid_argument("localisation profile '" + name + "': expected gnss or rtk");
}

Localisation::Localisation(const LocalisationParameters& parameters, std::uint64_t seed)
    : parameters_(parameters), rng_(seed) {
  parameters_.validate();
}

double Localisation::gaussian(double stddev) {
  if (stddev <= 0.0) {
    return 0.0;
  }
  return std::normal_distribution<double>(0.0, stddev)(rng_);
}

LocalisationMeasurement Localisation::measure(const Pose2D& true_pose, const BodyTwist& true_twist,
                                              double stamp, double dt_since_last) {
  if (!(dt_since_last >= 0.0) || !std::isfinite(dt_since_last)) {
    throw std::invalid_argument("Localisation::measure: dt_since_last must be finite and >= 0");
  }
  const LocalisationParameters& p = parameters_;
  if (!bias_initialised_) {
    // Start from the stationary distribution.
    bias_x_ = gaussian(p.position_bias_stddev);
    bias_y_ = gaussian(p.position_bias_stddev);
    bias_initialised_ = true;
  } else {
    const double rho = std::exp(-dt_since_last / p.position_bias_correlation_time);
    const double scale = std::sqrt(1.0 - rho * rho);
    bias_x_ = rho * bias_x_ + gaussian(p.position_bias_stddev * scale);
    bias_y_ = rho * bias_y_ + gaussian(p.position_bias_stddev * scale);
  }
  LocalisationMeasurement m;
  m.stamp = stamp;
  m.pose.x = true_pose.x + bias_x_ + gaussian(p.position_stddev);
  m.pose.y = true_pose.y + bias_y_ + gaussian(p.position_stddev);
  m.pose.theta = wrapAngle(true_pose.theta + gaussian(p.yaw_stddev));
  m.twist.vx = true_twist.vx + gaussian(p.linear_velocity_stddev);
  m.twist.vy = true_twist.vy + gaussian(p.linear_velocity_stddev);
  m.twist.wz = true_twist.wz + gaussian(p.angular_velocity_stddev);
  return m;
}

}  // namespace orchard_nav::sim
