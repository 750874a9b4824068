// The soak program's LiDAR: a 64-beam, 45° vertical field Ouster-style scan (organised,
// height 64 × width = columns, the Ouster driver's 48-byte point layout: x, y, z, intensity
// float32 at 0, 4, 8, 16; t uint32 at 20; reflectivity, ring, ambient uint16 at 24, 26, 28;
// range uint32 [mm] at 32) of an orchard row seen from a robot driving along +x: flat ground
// and two rows of trunks (radius 0.1 m, 1.3 m tall) 4.5 m apart every 1.5 m, ray-cast exactly.
// Misses are NaN holes, as perception expects from a real scan. A few millimetres of range
// noise make every scan different.
#pragma once

#include <cstdint>
#include <vector>

#include "orchard_nav/geometry/point_cloud_data.hpp"

namespace orchard_nav::reliability {

struct ScanParameters {
  std::uint32_t beams = 64;                  ///< rows (height)
  std::uint32_t columns = 2048;              ///< azimuth samples per turn (width), 512..4096
  double vertical_fov = 0.7853981633974483;  ///< [rad] total, symmetric about level (45°)
  double sensor_height = 0.9;                ///< [m] above the ground (params/perception.yaml)
  double sensor_forward = 0.3;               ///< [m] ahead of base_link
  double max_range = 60.0;                   ///< [m] farther returns are NaN holes
  double row_half_spacing = 2.25;            ///< [m] trunk rows at y = ±this
  double plant_spacing = 1.5;                ///< [m] along x
  double trunk_radius = 0.1;                 ///< [m]
  double trunk_height = 1.3;                 ///< [m]
  double range_noise = 0.005;                ///< [m] half-width of uniform range noise
};

class ScanGenerator {
 public:
  explicit ScanGenerator(const ScanParameters& parameters);

  /// The scan of a robot at (robot_x, 0) heading +x, in frame os_sensor, stamped `stamp_ns`.
  PointCloudData scan(double robot_x, std::int64_t stamp_ns);

 private:
  /// Horizontal distance from the sensor to the nearest trunk along one azimuth, or +inf.
  double trunkDistance(double sensor_x, double azimuth) const;

  ScanParameters p_;
  std::vector<double> elevations_, cos_el_, tan_el_;
  std::uint64_t noise_state_ = 0x9E3779B97F4A7C15ULL;
};

}  // namespace orchard_nav::reliability
