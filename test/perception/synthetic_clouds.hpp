// Synthetic LiDAR scenes and PointCloud2 builders shared by the perception tests and the
// benchmark. Header-only; deterministic for a given seed.
//
// The scene is an orchard-like world: a ground plane rising along world x with a given slope,
// vertical cylinders (trunks) and axis-aligned boxes. castScan ray-casts an Ouster-style
// spinning LiDAR (rows = beams over a symmetric vertical field, columns = azimuth steps) from
// a sensor pose in the world, so point density and occlusion are those of a real scan.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "orchard_nav/geometry/point_cloud_data.hpp"

namespace orchard_nav::perception::synthetic {

constexpr double kPi = 3.14159265358979323846;

struct Trunk {
  double x = 0.0, y = 0.0;  ///< axis position in the world, m
  double radius = 0.1;      ///< m
  double height = 2.5;      ///< above the ground at (x, y), m
};

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< world, m
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

struct Scene {
  double ground_slope = 0.0;  ///< rad; ground z = ground_z0 + tan(slope) * x (rises along +x)
  double ground_z0 = 0.0;     ///< m
  double ground_noise = 0.0;  ///< standard deviation of the ground's vertical noise, m
  std::vector<Trunk> trunks;
  std::vector<Box> boxes;

  double groundZ(double x) const { return ground_z0 + std::tan(ground_slope) * x; }
};

struct ScanConfig {
  int rows = 64;
  int cols = 2048;
  double vertical_fov = 45.0 * kPi / 180.0;  ///< symmetric about the horizon, rad
  double min_range = 0.5;                    ///< m; closer hits are holes
  double max_range = 60.0;                   ///< m; no hit within it is a hole
  double range_noise = 0.0;                  ///< standard deviation along the ray, m
  double dropout = 0.0;                      ///< probability that a hit is reported as a hole
  std::uint32_t seed = 1;
};

/// The ray (unit direction, sensor frame) of beam `row` (0 = top) and column `col`
/// (azimuth 0 along +x, counter-clockwise).
inline Eigen::Vector3d beamDirection(const ScanConfig& config, int row, int col) {
  const double elevation =
      config.vertical_fov / 2.0 - config.vertical_fov * row / std::max(1, config.rows - 1);
  const double azimuth = 2.0 * kPi * col / config.cols;
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

namespace detail {

inline double hitGround(const Scene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  // o.z + t d.z = z0 + k (o.x + t d.x)
  const double k = std::tan(s.ground_slope);
  const double denominator = d.z() - k * d.x();
  if (std::fabs(denominator) < 1e-12) {
    return std::numeric_limits<double>::infinity();
  }
  const double t = (s.ground_z0 + k * o.x() - o.z()) / denominator;
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

inline double hitTrunk(const Scene& s, const Trunk& trunk, const Eigen::Vector3d& o,
                       const Eigen::Vector3d& d) {
  const double ox = o.x() - trunk.x;
  const double oy = o.y() - trunk.y;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = 2.0 * (ox * d.x() + oy * d.y());
  const double c = ox * ox + oy * oy - trunk.radius * trunk.radius;
  const double discriminant = b * b - 4.0 * a * c;
  if (a < 1e-12 || discriminant < 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  const double t = (-b - std::sqrt(discriminant)) / (2.0 * a);
  const double z = o.z() + t * d.z();
  const double base = s.groundZ(trunk.x);
  if (t <= 0.0 || z < base || z > base + trunk.height) {
    return std::numeric_limits<double>::infinity();
  }
  return t;
}

inline double hitBox(const Box& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(d[i]) < 1e-12) {
      if (o[i] < box.min[i] || o[i] > box.max[i]) {
        return std::numeric_limits<double>::infinity();
      }
      continue;
    }
    double t0 = (box.min[i] - o[i]) / d[i];
    double t1 = (box.max[i] - o[i]) / d[i];
    if (t0 > t1) {
      std::swap(t0, t1);
    }
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far || t_near <= 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  return t_near;
}

}  // namespace detail

/// Ray-casts one scan; returns rows*cols points in the SENSOR frame, row-major, with NaN for
/// holes (no hit within [min_range, max_range], or a dropout).
inline std::vector<Eigen::Vector3f> castScan(const Scene& scene,
                                             const Eigen::Isometry3d& world_from_sensor,
                                             const ScanConfig& config) {
  std::mt19937 rng(config.seed);
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const Eigen::Vector3d origin = world_from_sensor.translation();
  const Eigen::Isometry3d sensor_from_world = world_from_sensor.inverse();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> points(static_cast<std::size_t>(config.rows) * config.cols,
                                      Eigen::Vector3f(nan, nan, nan));
  for (int row = 0; row < config.rows; ++row) {
    for (int col = 0; col < config.cols; ++col) {
      const Eigen::Vector3d d = world_from_sensor.linear() * beamDirection(config, row, col);
      double t = detail::hitGround(scene, origin, d);
      bool is_ground = true;
      for (const Trunk& trunk : scene.trunks) {
        const double ti = detail::hitTrunk(scene, trunk, origin, d);
        if (ti < t) {
          t = ti;
          is_ground = false;
        }
      }
      for (const Box& box : scene.boxes) {
        const double ti = detail::hitBox(box, origin, d);
        if (ti < t) {
          t = ti;
          is_ground = false;
        }
      }
      const double noise = config.range_noise * unit_normal(rng);
      const double ground_noise = scene.ground_noise * unit_normal(rng);
      const bool dropped = uniform(rng) < config.dropout;
      if (!(t >= config.min_range && t <= config.max_range) || dropped) {
        continue;
      }
      Eigen::Vector3d hit = origin + (t + noise) * d;
      if (is_ground) {
        hit.z() += ground_noise;
      }
      points[static_cast<std::size_t>(row) * config.cols + col] =
          (sensor_from_world * hit).cast<float>();
    }
  }
  return points;
}

/// One field of a layout built by packCloud (x, y and z take their values from the points;
/// any other field is filled with the byte 0xA5).
struct FieldSpec {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = PointFieldData::kFloat32;
  std::uint32_t count = 1;
};

inline std::size_t specSize(std::uint8_t datatype) {
  switch (datatype) {
    case PointFieldData::kInt8:
    case PointFieldData::kUint8:
      return 1;
    case PointFieldData::kInt16:
    case PointFieldData::kUint16:
      return 2;
    case PointFieldData::kFloat64:
      return 8;
    default:
      return 4;
  }
}

/// Writes `value` as `datatype` (integers rounded to nearest) at p.
inline void writeValue(std::uint8_t* p, std::uint8_t datatype, double value) {
  const auto store = [p](auto v) { std::memcpy(p, &v, sizeof(v)); };
  switch (datatype) {
    case PointFieldData::kInt8:
      store(static_cast<std::int8_t>(std::lround(value)));
      break;
    case PointFieldData::kUint8:
      store(static_cast<std::uint8_t>(std::lround(value)));
      break;
    case PointFieldData::kInt16:
      store(static_cast<std::int16_t>(std::lround(value)));
      break;
    case PointFieldData::kUint16:
      store(static_cast<std::uint16_t>(std::lround(value)));
      break;
    case PointFieldData::kInt32:
      store(static_cast<std::int32_t>(std::lround(value)));
      break;
    case PointFieldData::kUint32:
      store(static_cast<std::uint32_t>(std::lround(value)));
      break;
    case PointFieldData::kFloat64:
      store(value);
      break;
    default:
      store(static_cast<float>(value));
      break;
  }
}

/// A little-endian cloud of height*width points (row-major) in the given layout.
/// @pre points.size() == height * width; every field fits in point_step.
inline PointCloudData packCloud(const std::vector<Eigen::Vector3f>& points, std::uint32_t height,
                                std::uint32_t width, const std::vector<FieldSpec>& layout,
                                std::uint32_t point_step,
                                const std::string& frame_id = "os_lidar") {
  PointCloudData cloud;
  cloud.frame_id = frame_id;
  cloud.height = height;
  cloud.width = width;
  cloud.point_step = point_step;
  cloud.row_step = point_step * width;
  cloud.is_bigendian = false;
  cloud.is_dense = false;
  for (const FieldSpec& spec : layout) {
    cloud.fields.push_back(PointFieldData{spec.name, spec.offset, spec.datatype, spec.count});
  }
  cloud.data.assign(static_cast<std::size_t>(cloud.row_step) * height, 0xA5);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint8_t* point = cloud.data.data() + i * point_step;
    for (const FieldSpec& spec : layout) {
      const int axis = spec.name == "x" ? 0 : spec.name == "y" ? 1 : spec.name == "z" ? 2 : -1;
      if (axis >= 0) {
        writeValue(point + spec.offset, spec.datatype, points[i][axis]);
      }
    }
  }
  return cloud;
}

/// The ouster-ros driver's 48-byte point: x0 y4 z8 (pad 12) intensity16 t20(uint32)
/// reflectivity24(uint16) ring26(uint16) ambient28(uint16) (pad 30) range32(uint32) (pad to 48).
inline std::vector<FieldSpec> ousterLayout() {
  return {
      {"x", 0, PointFieldData::kFloat32, 1},    {"y", 4, PointFieldData::kFloat32, 1},
      {"z", 8, PointFieldData::kFloat32, 1},    {"intensity", 16, PointFieldData::kFloat32, 1},
      {"t", 20, PointFieldData::kUint32, 1},    {"reflectivity", 24, PointFieldData::kUint16, 1},
      {"ring", 26, PointFieldData::kUint16, 1}, {"ambient", 28, PointFieldData::kUint16, 1},
      {"range", 32, PointFieldData::kUint32, 1}};
}

/// An organised rows x cols cloud in the Ouster layout; ring and t are filled as the driver
/// fills them (ring = row, t = column * scan period / cols, range in mm).
inline PointCloudData packOuster(const std::vector<Eigen::Vector3f>& points, std::uint32_t rows,
                                 std::uint32_t cols) {
  PointCloudData cloud = packCloud(points, rows, cols, ousterLayout(), 48);
  for (std::uint32_t row = 0; row < rows; ++row) {
    for (std::uint32_t col = 0; col < cols; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * cols + col;
      std::uint8_t* point = cloud.data.data() + i * 48;
      const double range = points[i].allFinite() ? points[i].cast<double>().norm() : 0.0;
      writeValue(point + 16, PointFieldData::kFloat32, 100.0);
      writeValue(point + 20, PointFieldData::kUint32, col * (100'000'000.0 / cols));
      writeValue(point + 26, PointFieldData::kUint16, row);
      writeValue(point + 32, PointFieldData::kUint32, range * 1000.0);
    }
  }
  return cloud;
}

/// An orchard block in the world: two tree rows at y = +-row_spacing/2, trees every
/// plant_spacing from x_begin to x_end, trunk radius 0.1 m, height 2.5 m.
inline std::vector<Trunk> orchardRows(double row_spacing, double plant_spacing, double x_begin,
                                      double x_end) {
  std::vector<Trunk> trunks;
  for (double x = x_begin; x <= x_end + 1e-9; x += plant_spacing) {
    trunks.push_back(Trunk{x, row_spacing / 2.0, 0.1, 2.5});
    trunks.push_back(Trunk{x, -row_spacing / 2.0, 0.1, 2.5});
  }
  return trunks;
}

}  // namespace orchard_nav::perception::synthetic
