#include "soak_scan.hpp"

#include "orchard_nav/ros/time.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace orchard_nav::reliability {
namespace {

constexpr std::uint32_t kPointStep = 48;

void put(std::vector<std::uint8_t>& data, std::size_t at, const void* value, std::size_t n) {
  std::memcpy(data.data() + at, value, n);
}

}  // namespace

ScanGenerator::ScanGenerator(const ScanParameters& parameters) : p_(parameters) {
  for (std::uint32_t b = 0; b < p_.beams; ++b) {
    // Row 0 is the top beam, as in an Ouster scan.
    const double el = p_.vertical_fov * (0.5 - static_cast<double>(b) / (p_.beams - 1));
    elevations_.push_back(el);
    cos_el_.push_back(std::cos(el));
    tan_el_.push_back(std::tan(el));
  }
}

double ScanGenerator::trunkDistance(double sensor_x, double azimuth) const {
  const double dx = std::cos(azimuth), dy = std::sin(azimuth);
  double best = std::numeric_limits<double>::infinity();
  const double reach = p_.max_range;
  const long first = static_cast<long>(std::floor((sensor_x - reach) / p_.plant_spacing));
  const long last = static_cast<long>(std::ceil((sensor_x + reach) / p_.plant_spacing));
  for (const double row_y : {-p_.row_half_spacing, p_.row_half_spacing}) {
    if (row_y * dy <= 0.0) continue;  // the ray heads away from this row
    for (long k = first; k <= last; ++k) {
      // Ray o + t d against the circle at c = (k s, row_y): t = b - sqrt(b² - |o-c|² + r²).
      const double cx = k * p_.plant_spacing - sensor_x, cy = row_y;
      const double b = cx * dx + cy * dy;
      if (b <= 0.0) continue;
      const double disc = b * b - (cx * cx + cy * cy) + p_.trunk_radius * p_.trunk_radius;
      if (disc < 0.0) continue;
      const double t = b - std::sqrt(disc);
      if (t > 0.0 && t < best) best = t;
    }
  }
  return best;
}

PointCloudData ScanGenerator::scan(double robot_x, std::int64_t stamp_ns) {
  PointCloudData cloud;
  cloud.frame_id = "os_sensor";
  const auto stamp = ros::timeFromNanoseconds(stamp_ns);
  cloud.stamp_sec = stamp.sec();
  cloud.stamp_nanosec = stamp.nanosec();
  cloud.height = p_.beams;
  cloud.width = p_.columns;
  cloud.point_step = kPointStep;
  cloud.row_step = kPointStep * p_.columns;
  cloud.is_bigendian = false;
  cloud.is_dense = false;
  cloud.fields = {
      {"x", 0, PointFieldData::kFloat32, 1},    {"y", 4, PointFieldData::kFloat32, 1},
      {"z", 8, PointFieldData::kFloat32, 1},    {"intensity", 16, PointFieldData::kFloat32, 1},
      {"t", 20, PointFieldData::kUint32, 1},    {"reflectivity", 24, PointFieldData::kUint16, 1},
      {"ring", 26, PointFieldData::kUint16, 1}, {"ambient", 28, PointFieldData::kUint16, 1},
      {"range", 32, PointFieldData::kUint32, 1}};
  cloud.data.assign(static_cast<std::size_t>(cloud.row_step) * cloud.height, 0);
  const double sensor_x = robot_x + p_.sensor_forward;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t c = 0; c < p_.columns; ++c) {
    // Column 0 looks backwards and the azimuth sweeps counter-clockwise, as an Ouster does.
    const double azimuth = M_PI - 2.0 * M_PI * c / p_.columns;
    const double trunk = trunkDistance(sensor_x, azimuth);
    const auto t_ns = static_cast<std::uint32_t>(100000000ULL * c / p_.columns);
    for (std::uint32_t b = 0; b < p_.beams; ++b) {
      double horizontal = std::numeric_limits<double>::infinity();
      float intensity = 0.0F;
      const double z_at_trunk = p_.sensor_height + trunk * tan_el_[b];
      if (std::isfinite(trunk) && z_at_trunk >= 0.0 && z_at_trunk <= p_.trunk_height) {
        horizontal = trunk;
        intensity = 80.0F;
      } else if (tan_el_[b] < 0.0) {
        horizontal = p_.sensor_height / -tan_el_[b];  // the ground
        intensity = 20.0F;
      }
      double range = horizontal / cos_el_[b];
      float xyz[3] = {nan, nan, nan};
      std::uint32_t range_mm = 0;
      if (range <= p_.max_range) {
        noise_state_ = noise_state_ * 6364136223846793005ULL + 1442695040888963407ULL;
        const double u = static_cast<double>(noise_state_ >> 11) / 9007199254740992.0;
        range += p_.range_noise * (2.0 * u - 1.0);
        const double h = range * cos_el_[b];
        xyz[0] = static_cast<float>(h * std::cos(azimuth));
        xyz[1] = static_cast<float>(h * std::sin(azimuth));
        xyz[2] = static_cast<float>(range * std::sin(elevations_[b]));
        range_mm = static_cast<std::uint32_t>(range * 1000.0);
      }
      const std::size_t at = static_cast<std::size_t>(b) * cloud.row_step + c * kPointStep;
      const std::uint16_t ring = static_cast<std::uint16_t>(b), reflectivity = 10, ambient = 5;
      put(cloud.data, at, xyz, sizeof xyz);
      put(cloud.data, at + 16, &intensity, 4);
      put(cloud.data, at + 20, &t_ns, 4);
      put(cloud.data, at + 24, &reflectivity, 2);
      put(cloud.data, at + 26, &ring, 2);
      put(cloud.data, at + 28, &ambient, 2);
      put(cloud.data, at + 32, &range_mm, 4);
    }
  }
  return cloud;
}

}  // namespace orchard_nav::reliability
