#include "orchard_nav/sim/simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "orchard_nav/sim/random.hpp"
#include "validation.hpp"

namespace orchard_nav::sim {
namespace {

constexpr const char* kOwner = "SimulatorParameters";
// A sample is due when the clock is within this of its time (absorbs summation round-off).
constexpr double kTimeEpsilon = 1e-9;

// Re-throws a nested validate() error with the section prefixed to the field name.
template <class P>
void validateSection(const P& section, const std::string& prefix) {
  try {
    section.validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::size_t colon = what.find(": ");
    const std::string field = colon == std::string::npos ? what : what.substr(colon + 2);
    throw std::invalid_argument(std::string(kOwner) + ": " + prefix + "." + field);
  }
}

SimulatorParameters validated(const SimulatorParameters& parameters) {
  parameters.validate();
  return parameters;
}

}  // namespace

void SimulatorParameters::validate() const {
  detail::require(std::isfinite(physics_dt) && physics_dt > 0.0 && physics_dt <= 0.1, kOwner,
                  "physics_dt", physics_dt, "a step in (0, 0.1] s");
  detail::require(
      std::isfinite(localisation_rate) && localisation_rate > 0.0 && localisation_rate <= 1000.0,
      kOwner, "localisation_rate", localisation_rate, "a rate in (0, 1000] Hz");
  detail::requireFinite(kOwner, "initial_x", initial_x);
  detail::requireFinite(kOwner, "initial_y", initial_y);
  detail::requireFinite(kOwner, "initial_yaw", initial_yaw);
  validateSection(vehicle, "vehicle");
  validateSection(lidar, "lidar");
  validateSection(localisation, "localisation");
}

Simulator::Simulator(World world, const SimulatorParameters& parameters, std::uint64_t seed)
    : parameters_(validated(parameters)),
      world_(std::move(world)),
      vehicle_(parameters_.vehicle,
               Pose2D{parameters_.initial_x, parameters_.initial_y, parameters_.initial_yaw},
               deriveSeed(seed, RandomStream::kVehicle)),
      localisation_(parameters_.localisation, deriveSeed(seed, RandomStream::kLocalisation)),
      lidar_(parameters_.lidar),
      lidar_rng_(deriveSeed(seed, RandomStream::kLidar)) {
  sampleLocalisation();
  sampleLidar();
  min_clearance_ = clearance();
  trackSafety();
}

void Simulator::step(const VelocityCommand& command, double dt) {
  if (!(dt > 0.0) || !(dt <= 3600.0)) {
    throw std::invalid_argument("Simulator::step: dt = " + std::to_string(dt) +
                                ", expected a finite value in (0, 3600] s");
  }
  const auto substeps =
      static_cast<std::uint64_t>(std::ceil(dt / parameters_.physics_dt - kTimeEpsilon));
  const std::uint64_t n = std::max<std::uint64_t>(substeps, 1);
  const double h = dt / static_cast<double>(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    vehicle_.step(command, h);
    time_ += h;
    trackSafety();
    if (time_ + kTimeEpsilon >=
        static_cast<double>(localisation_samples_) / parameters_.localisation_rate) {
      sampleLocalisation();
    }
    if (time_ + kTimeEpsilon >= static_cast<double>(lidar_samples_) / parameters_.lidar.rate) {
      sampleLidar();
    }
  }
}

void Simulator::sampleLocalisation() {
  const double dt = localisation_samples_ == 0 ? 0.0 : time_ - measurement_.stamp;
  measurement_ = localisation_.measure(vehicle_.pose(), vehicle_.twist(), time_, dt);
  measurement_taken_ = false;
  // Next due time: the first multiple of the period after now.
  localisation_samples_ =
      static_cast<std::uint64_t>(std::floor(time_ * parameters_.localisation_rate + kTimeEpsilon)) +
      1;
}

void Simulator::sampleLidar() {
  lidar_samples_ =
      static_cast<std::uint64_t>(std::floor(time_ * parameters_.lidar.rate + kTimeEpsilon)) + 1;
  if (!parameters_.lidar_enabled) {
    return;
  }
  const Eigen::Isometry3d pose = trueSensorPose();
  std::optional<LidarScan> scan;
  if (parameters_.lidar.motion_distortion) {
    // The sweep that ends now began at the previous due time.
    if (sweep_start_) {
      scan = lidar_.scanSweep(world_, sweep_start_->pose, pose, sweep_start_->time, lidar_rng_);
    }
    sweep_start_ = SweepStart{pose, time_};
  } else {
    scan = lidar_.scan(world_, pose, time_, lidar_rng_);
  }
  if (!scan) {
    return;
  }
  if (pending_scan_) {
    ++dropped_scans_;
  }
  pending_scan_ = std::move(scan);
}

void Simulator::trackSafety() {
  const Clearance now = clearance();
  if (now.distance < min_clearance_.distance) {
    min_clearance_ = now;
  }
  if (!first_collision_ && now.distance <= 0.0) {
    first_collision_ = CollisionEvent{time_, now.nearest};
  }
}

Eigen::Isometry3d Simulator::trueBasePose3d() const {
  const Pose2D& p = vehicle_.pose();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (!parameters_.follow_terrain) {
    t.translate(Eigen::Vector3d(p.x, p.y, 0.0));
    t.rotate(Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()));
    return t;
  }
  // Body z = ground normal; body x = the heading lifted onto the tangent plane.
  const HeightField& ground = world_.ground();
  const Eigen::Vector2d g = ground.gradient(p.x, p.y);
  const double c = std::cos(p.theta);
  const double s = std::sin(p.theta);
  const Eigen::Vector3d z_axis = ground.normal(p.x, p.y);
  const Eigen::Vector3d x_axis = Eigen::Vector3d(c, s, g.x() * c + g.y() * s).normalized();
  const Eigen::Vector3d y_axis = z_axis.cross(x_axis);
  Eigen::Matrix3d r;
  r.col(0) = x_axis;
  r.col(1) = y_axis;
  r.col(2) = z_axis;
  t.linear() = r;
  t.translation() = Eigen::Vector3d(p.x, p.y, ground.height(p.x, p.y));
  return t;
}

Eigen::Isometry3d Simulator::trueSensorPose() const {
  return trueBasePose3d() * parameters_.lidar.mountingPose();
}

std::optional<LocalisationMeasurement> Simulator::takeMeasurement() {
  if (measurement_taken_) {
    return std::nullopt;
  }
  measurement_taken_ = true;
  return measurement_;
}

std::optional<LidarScan> Simulator::scan() {
  std::optional<LidarScan> out = std::move(pending_scan_);
  pending_scan_.reset();
  return out;
}

CollisionReport Simulator::collision() const {
  return checkCollision(world_, footprintAt(vehicle_.pose(), parameters_.vehicle));
}

Clearance Simulator::clearance() const {
  return minimumClearance(world_, footprintAt(vehicle_.pose(), parameters_.vehicle));
}

}  // namespace orchard_nav::sim
