// A spinning multi-beam LiDAR like an Ouster OS1-64, ray cast against the World.
//
// Beam layout (as the Ouster ROS driver's destaggered, organised cloud):
//   ring i (row i, 0 = top beam): elevation  e_i = +fov/2 − i·fov/(beams − 1)
//   column j:                     azimuth    a_j = π − 2π·j/columns
// so column 0 looks backwards (−x), column columns/2 straight ahead (+x), and azimuth
// decreases with j (the sensor spins clockwise seen from above). Beam direction in the sensor
// frame: (cos e·cos a, cos e·sin a, sin e). Columns are acquired in index order over one turn:
// scanSweep() measures column j from the pose at fraction j/columns of the sweep (the motion
// distortion of a real spinning sensor, with each point's time offset in field t), scan()
// from a single pose. The vehicle's own body is not modelled.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "orchard_nav/geometry/point_cloud_data.hpp"
#include "orchard_nav/sim/world.hpp"

namespace orchard_nav::sim {

struct LidarParameters {
  int beams = 64;      ///< vertical channels [-], 2 … 256 (OS1: 32, 64, 128)
  int columns = 1024;  ///< azimuth samples per turn [-], 16 … 4096 (OS1: 512, 1024, 2048)
  double vertical_fov = 0.7853981633974483;  ///< full vertical field [rad], (0, π); OS1: 45°
  double rate = 10.0;                        ///< turns per second [Hz], (0, 100]; OS1: 10 or 20
  double min_range = 0.3;                    ///< closer returns are dropped [m], [0, max_range)
  double max_range = 100.0;                  ///< farther surfaces give no return [m], (0, 1000]
  double range_noise_stddev = 0.02;  ///< Gaussian range noise σ [m], [0, 1]; OS1 ≈ 0.01–0.03
  /// Mean depth a beam travels into foliage before it returns [m], [0, 10]. 0: canopies are
  /// opaque surfaces. > 0: on entering a canopy the beam draws a depth δ ~ Exp(mean) and
  /// returns from entry + δ unless it leaves the canopy or meets a solid surface first, in
  /// which case it carries on (leafy canopies give scattered returns and let beams through to
  /// the trunks and rows behind). 0.2–0.5 m suits a leafy apple canopy.
  double canopy_penetration_mean = 0.0;
  // Mounting pose of the sensor frame in base_link (x forward, z up), applied as
  // T = Translation(x, y, z) · Rz(yaw) · Ry(pitch) · Rx(roll).
  double mount_x = 0.3;                ///< [m]
  double mount_y = 0.0;                ///< [m]
  double mount_z = 0.9;                ///< height above base_link [m]
  double mount_roll = 0.0;             ///< [rad]
  double mount_pitch = 0.0;            ///< [rad], positive tilts the sensor nose down
  double mount_yaw = 0.0;              ///< [rad]
  std::string frame_id = "os_sensor";  ///< frame_id of the cloud, non-empty
  /// Simulator only. true: each scan is a sweep over one period, column j measured from the
  /// pose at its own time, stamped at the sweep start and available at its end (as the Ouster
  /// driver publishes); false: a snapshot at the due time, stamped and available then.
  bool motion_distortion = false;

  /// Throws std::invalid_argument naming the first invalid field.
  void validate() const;

  /// base_link → sensor transform from the mount_* fields.
  Eigen::Isometry3d mountingPose() const;
};

/// One turn of the sensor.
struct LidarScan {
  /// Organised cloud, height = beams, width = columns, sensor frame, fields x, y, z,
  /// intensity (float32) and ring (uint16), plus t (uint32, ns after the stamp at which the
  /// column was measured, as the Ouster driver's field t) for a sweep; little-endian,
  /// is_dense = false; beams without a return have x = y = z = NaN and intensity 0 (they keep
  /// their ring and t).
  PointCloudData cloud;
  /// Measured range of beam (ring, column) at ranges[ring·columns + column] [m], NaN for no
  /// return.
  std::vector<float> ranges;
  /// What each beam hit (ground truth; kNone for no return), same indexing as ranges.
  std::vector<ObjectKind> hit_kinds;
  int beams = 0;
  int columns = 0;

  /// Throw std::out_of_range outside 0 ≤ ring < beams, 0 ≤ column < columns.
  float range(int ring, int column) const { return ranges.at(checkedIndex(ring, column)); }
  ObjectKind hitKind(int ring, int column) const {
    return hit_kinds.at(checkedIndex(ring, column));
  }
  std::size_t checkedIndex(int ring, int column) const {
    if (ring < 0 || ring >= beams || column < 0 || column >= columns) {
      throw std::out_of_range("LidarScan: beam (" + std::to_string(ring) + ", " +
                              std::to_string(column) + ") outside the scan");
    }
    return index(ring, column);
  }
  std::size_t index(int ring, int column) const {
    return static_cast<std::size_t>(ring) * static_cast<std::size_t>(columns) +
           static_cast<std::size_t>(column);
  }
};

/// Byte layout of a cloud point. scan(): point_step 20, x@0, y@4, z@8, intensity@12, ring@16,
/// 2 bytes padding. scanSweep() appends t@20 (point_step 24).
struct LidarPointLayout {
  static constexpr std::uint32_t kX = 0;
  static constexpr std::uint32_t kY = 4;
  static constexpr std::uint32_t kZ = 8;
  static constexpr std::uint32_t kIntensity = 12;
  static constexpr std::uint32_t kRing = 16;
  static constexpr std::uint32_t kPointStep = 20;
  static constexpr std::uint32_t kTime = 20;
  static constexpr std::uint32_t kPointStepWithTime = 24;
};

class Lidar {
 public:
  /// Throws std::invalid_argument if the parameters do not validate.
  explicit Lidar(const LidarParameters& parameters);

  /// e_i [rad]. @pre 0 ≤ ring < beams.
  double elevation(int ring) const;
  /// a_j [rad]. @pre 0 ≤ column < columns.
  double azimuth(int column) const;
  /// Unit beam direction in the sensor frame.
  const Eigen::Vector3d& beamDirection(int ring, int column) const {
    return directions_[static_cast<std::size_t>(ring) * parameters_.columns + column];
  }

  /// Casts every beam from world_T_sensor into the world. A surface at true range r in
  /// [min_range, max_range] returns r + n, n ~ N(0, σ²) drawn from rng in row-major beam order
  /// (no draw when σ = 0; foliage depths are drawn before the beam's noise); others give no
  /// return. The measured point is (r + n)·direction.
  /// Intensity is synthetic: 255·ρ·|cos(incidence)| with ρ = 0.15 ground, 0.3 trunk,
  /// 0.2 canopy, 0.6 obstacles. The cloud is stamped with stamp_seconds (≥ 0). Throws
  /// std::invalid_argument for a negative or non-finite stamp or a non-finite pose.
  LidarScan scan(const World& world, const Eigen::Isometry3d& world_T_sensor, double stamp_seconds,
                 std::mt19937_64& rng) const;

  /// As scan(), but column j is cast from the pose at fraction s = j/columns of one sweep from
  /// world_T_start to world_T_end (translation interpolated linearly, rotation by slerp) and
  /// its points carry the extra field t = s/rate; stamp_seconds is the sweep start.
  LidarScan scanSweep(const World& world, const Eigen::Isometry3d& world_T_start,
                      const Eigen::Isometry3d& world_T_end, double stamp_seconds,
                      std::mt19937_64& rng) const;

  /// The true (noise-free) first return of one beam: the first surface hit within max_range,
  /// with foliage penetration when canopy_penetration_mean > 0 (draws from rng).
  std::optional<WorldHit> castBeam(const World& world, const Ray& ray, std::mt19937_64& rng) const;

  const LidarParameters& parameters() const { return parameters_; }

  /// The PointField list of the cloud (names, offsets, datatypes); with_time adds t (sweeps).
  static std::vector<PointFieldData> pointFields(bool with_time = false);

 private:
  LidarScan cast(const World& world, const Eigen::Isometry3d& world_T_start,
                 const Eigen::Isometry3d& world_T_end, double sweep_seconds, double stamp_seconds,
                 std::mt19937_64& rng) const;

  LidarParameters parameters_;
  std::vector<Eigen::Vector3d> directions_;
};

}  // namespace orchard_nav::sim
