#include "orchard_nav/sim/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "validation.hpp"

namespace orchard_nav::sim {
namespace {

constexpr const char* kOwner = "LidarParameters";
constexpr double kPi = 3.141592653589793;
// Foliage: surfaces a beam may cross before it is given up, and the step past each one [m].
constexpr int kMaxSurfaceCrossings = 16;
constexpr double kCrossingEpsilon = 1e-7;

double reflectivity(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::kGround:
      return 0.15;
    case ObjectKind::kTrunk:
      return 0.3;
    case ObjectKind::kCanopy:
      return 0.2;
    case ObjectKind::kBox:
    case ObjectKind::kCylinder:
      return 0.6;
    case ObjectKind::kNone:
      break;
  }
  return 0.0;
}

void writeFloat(std::uint8_t* p, float v) { std::memcpy(p, &v, sizeof v); }

// Little-endian on every platform, as is_bigendian = false promises.
void writeUint16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFu);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

void writeUint32(std::uint8_t* p, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) {
    p[b] = static_cast<std::uint8_t>((v >> (8 * b)) & 0xFFu);
  }
}

}  // namespace

void LidarParameters::validate() const {
  using detail::require;
  require(beams >= 2 && beams <= 256, kOwner, "beams", beams, "an integer in [2, 256]");
  require(columns >= 16 && columns <= 4096, kOwner, "columns", columns,
          "an integer in [16, 4096] (Ouster: 512, 1024 or 2048)");
  require(std::isfinite(vertical_fov) && vertical_fov > 0.0 && vertical_fov < kPi, kOwner,
          "vertical_fov", vertical_fov, "an angle in (0, pi) rad");
  require(std::isfinite(rate) && rate > 0.0 && rate <= 100.0, kOwner, "rate", rate,
          "a rate in (0, 100] Hz");
  require(std::isfinite(max_range) && max_range > 0.0 && max_range <= 1000.0, kOwner, "max_range",
          max_range, "a range in (0, 1000] m");
  require(std::isfinite(min_range) && min_range >= 0.0 && min_range < max_range, kOwner,
          "min_range", min_range, "a range in [0, max_range)");
  detail::requireRange(kOwner, "range_noise_stddev", range_noise_stddev, 0.0, 1.0,
                       "a value in [0, 1] m");
  detail::requireRange(kOwner, "canopy_penetration_mean", canopy_penetration_mean, 0.0, 10.0,
                       "a value in [0, 10] m");
  detail::requireFinite(kOwner, "mount_x", mount_x);
  detail::requireFinite(kOwner, "mount_y", mount_y);
  detail::requireFinite(kOwner, "mount_z", mount_z);
  detail::requireFinite(kOwner, "mount_roll", mount_roll);
  detail::requireFinite(kOwner, "mount_pitch", mount_pitch);
  detail::requireFinite(kOwner, "mount_yaw", mount_yaw);
  require(!frame_id.empty(), kOwner, "frame_id", "\"\"", "a non-empty frame name");
}

Eigen::Isometry3d LidarParameters::mountingPose() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(mount_x, mount_y, mount_z));
  t.rotate(Eigen::AngleAxisd(mount_yaw, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(mount_pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(mount_roll, Eigen::Vector3d::UnitX()));
  return t;
}

Lidar::Lidar(const LidarParameters& parameters) : parameters_(parameters) {
  parameters_.validate();
  directions_.reserve(static_cast<std::size_t>(parameters_.beams) * parameters_.columns);
  for (int i = 0; i < parameters_.beams; ++i) {
    const double e = elevation(i);
    for (int j = 0; j < parameters_.columns; ++j) {
      const double a = azimuth(j);
      directions_.emplace_back(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    }
  }
}

double Lidar::elevation(int ring) const {
  return 0.5 * parameters_.vertical_fov - ring * parameters_.vertical_fov / (parameters_.beams - 1);
}

double Lidar::azimuth(int column) const { return kPi - 2.0 * kPi * column / parameters_.columns; }

std::vector<PointFieldData> Lidar::pointFields(bool with_time) {
  using L = LidarPointLayout;
  std::vector<PointFieldData> fields = {{"x", L::kX, PointFieldData::kFloat32, 1},
                                        {"y", L::kY, PointFieldData::kFloat32, 1},
                                        {"z", L::kZ, PointFieldData::kFloat32, 1},
                                        {"intensity", L::kIntensity, PointFieldData::kFloat32, 1},
                                        {"ring", L::kRing, PointFieldData::kUint16, 1}};
  if (with_time) {
    fields.push_back({"t", L::kTime, PointFieldData::kUint32, 1});
  }
  return fields;
}

std::optional<WorldHit> Lidar::castBeam(const World& world, const Ray& ray,
                                        std::mt19937_64& rng) const {
  const double mean = parameters_.canopy_penetration_mean;
  if (mean <= 0.0) {
    return world.castRay(ray, 0.0, parameters_.max_range);
  }
  // Walk surface to surface. Entering a canopy schedules a foliage return at entry + δ, kept
  // while the beam is inside that canopy; the earliest scheduled return wins if it comes before
  // the next surface.
  std::exponential_distribution<double> depth(1.0 / mean);
  std::vector<WorldHit> pending;  // one per canopy the beam is inside
  double t = 0.0;
  for (int crossing = 0; crossing < kMaxSurfaceCrossings; ++crossing) {
    const std::optional<WorldHit> hit = world.castRay(ray, t, parameters_.max_range);
    const auto first =
        std::min_element(pending.begin(), pending.end(),
                         [](const WorldHit& a, const WorldHit& b) { return a.t < b.t; });
    if (first != pending.end() && (!hit || first->t < hit->t)) {
      return first->t <= parameters_.max_range ? std::optional<WorldHit>(*first) : std::nullopt;
    }
    if (!hit || hit->object.kind != ObjectKind::kCanopy) {
      return hit;
    }
    if (hit->normal.dot(ray.direction) < 0.0) {
      pending.push_back(WorldHit{hit->t + depth(rng), hit->normal, hit->object});
    } else {
      // Leaving a canopy: its scheduled return did not happen.
      pending.erase(std::remove_if(pending.begin(), pending.end(),
                                   [&](const WorldHit& w) { return w.object == hit->object; }),
                    pending.end());
    }
    t = hit->t + kCrossingEpsilon;
  }
  return std::nullopt;
}

LidarScan Lidar::scan(const World& world, const Eigen::Isometry3d& world_T_sensor,
                      double stamp_seconds, std::mt19937_64& rng) const {
  return cast(world, world_T_sensor, world_T_sensor, 0.0, stamp_seconds, rng);
}

LidarScan Lidar::scanSweep(const World& world, const Eigen::Isometry3d& world_T_start,
                           const Eigen::Isometry3d& world_T_end, double stamp_seconds,
                           std::mt19937_64& rng) const {
  return cast(world, world_T_start, world_T_end, 1.0 / parameters_.rate, stamp_seconds, rng);
}

LidarScan Lidar::cast(const World& world, const Eigen::Isometry3d& world_T_start,
                      const Eigen::Isometry3d& world_T_end, double sweep_seconds,
                      double stamp_seconds, std::mt19937_64& rng) const {
  if (!std::isfinite(stamp_seconds) || stamp_seconds < 0.0) {
    throw std::invalid_argument("Lidar::scan: stamp_seconds must be finite and >= 0");
  }
  if (!world_T_start.matrix().allFinite() || !world_T_end.matrix().allFinite()) {
    throw std::invalid_argument("Lidar::scan: the sensor pose must be finite");
  }
  const LidarParameters& p = parameters_;
  LidarScan out;
  out.beams = p.beams;
  out.columns = p.columns;
  const std::size_t n = static_cast<std::size_t>(p.beams) * p.columns;
  out.ranges.assign(n, std::numeric_limits<float>::quiet_NaN());
  out.hit_kinds.assign(n, ObjectKind::kNone);

  PointCloudData& cloud = out.cloud;
  double whole = 0.0;
  const double fraction = std::modf(stamp_seconds, &whole);
  cloud.stamp_sec = static_cast<std::int32_t>(whole);
  cloud.stamp_nanosec = static_cast<std::uint32_t>(std::llround(fraction * 1e9));
  if (cloud.stamp_nanosec >= 1000000000u) {
    cloud.stamp_sec += 1;
    cloud.stamp_nanosec -= 1000000000u;
  }
  cloud.frame_id = p.frame_id;
  cloud.height = static_cast<std::uint32_t>(p.beams);
  cloud.width = static_cast<std::uint32_t>(p.columns);
  const bool with_time = sweep_seconds > 0.0;
  cloud.fields = pointFields(with_time);
  cloud.is_bigendian = false;
  cloud.point_step =
      with_time ? LidarPointLayout::kPointStepWithTime : LidarPointLayout::kPointStep;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = false;
  cloud.data.assign(static_cast<std::size_t>(cloud.row_step) * cloud.height, 0);

  // Sensor pose and time offset of every column.
  const Eigen::Quaterniond q_start(world_T_start.linear());
  const Eigen::Quaterniond q_end(world_T_end.linear());
  std::vector<Eigen::Matrix3d> rotations(static_cast<std::size_t>(p.columns));
  std::vector<Eigen::Vector3d> origins(static_cast<std::size_t>(p.columns));
  std::vector<std::uint32_t> column_ns(static_cast<std::size_t>(p.columns));
  for (int j = 0; j < p.columns; ++j) {
    const double s = static_cast<double>(j) / p.columns;
    rotations[j] = q_start.slerp(s, q_end).toRotationMatrix();
    origins[j] = (1.0 - s) * world_T_start.translation() + s * world_T_end.translation();
    column_ns[j] = static_cast<std::uint32_t>(std::llround(s * sweep_seconds * 1e9));
  }
  Ray ray;
  std::normal_distribution<double> noise(0.0, p.range_noise_stddev);
  const bool noisy = p.range_noise_stddev > 0.0;
  const float nan = std::numeric_limits<float>::quiet_NaN();

  for (int i = 0; i < p.beams; ++i) {
    for (int j = 0; j < p.columns; ++j) {
      const std::size_t k = out.index(i, j);
      std::uint8_t* point = cloud.data.data() + k * cloud.point_step;
      writeUint16(point + LidarPointLayout::kRing, static_cast<std::uint16_t>(i));
      if (with_time) {
        writeUint32(point + LidarPointLayout::kTime, column_ns[j]);
      }
      const Eigen::Vector3d& dir_sensor = directions_[k];
      ray.origin = origins[j];
      ray.direction = rotations[j] * dir_sensor;
      const std::optional<WorldHit> hit = castBeam(world, ray, rng);
      if (!hit || hit->t < p.min_range) {
        writeFloat(point + LidarPointLayout::kX, nan);
        writeFloat(point + LidarPointLayout::kY, nan);
        writeFloat(point + LidarPointLayout::kZ, nan);
        continue;
      }
      const double measured = std::max(0.0, hit->t + (noisy ? noise(rng) : 0.0));
      const Eigen::Vector3d xyz = measured * dir_sensor;
      const double cos_incidence = std::abs(hit->normal.dot(ray.direction));
      out.ranges[k] = static_cast<float>(measured);
      out.hit_kinds[k] = hit->object.kind;
      writeFloat(point + LidarPointLayout::kX, static_cast<float>(xyz.x()));
      writeFloat(point + LidarPointLayout::kY, static_cast<float>(xyz.y()));
      writeFloat(point + LidarPointLayout::kZ, static_cast<float>(xyz.z()));
      writeFloat(point + LidarPointLayout::kIntensity,
                 static_cast<float>(255.0 * reflectivity(hit->object.kind) * cos_incidence));
    }
  }
  return out;
}

}  // namespace orchard_nav::sim
