// A time-ordered buffer of odometry poses (odom <- base_link) with interpolation, so that a
// cloud is placed in `odom` with the robot pose at the cloud's own stamp rather than the
// latest one (at 0.6 m/s a 100 ms lag is 6 cm; while turning it is worse).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include <Eigen/Geometry>

namespace orchard_nav::perception {

/// builtin_interfaces/Time as one signed count of nanoseconds (exact; no double rounding).
inline std::int64_t toNanoseconds(std::int32_t sec, std::uint32_t nanosec) {
  return static_cast<std::int64_t>(sec) * 1'000'000'000 + static_cast<std::int64_t>(nanosec);
}

/// The pose of base_link in odom at one instant.
struct StampedPose {
  std::int64_t stamp_ns = 0;  ///< time, nanoseconds (same clock as the cloud stamps)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< metres, in odom
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< unit, odom <- base_link

  /// T_odom_base as a rigid transform.
  Eigen::Isometry3d transform() const;
};

/// Why a lookup failed. kNone means a pose was found.
enum class PoseLookupError {
  kNone = 0,
  kEmpty,          ///< no pose has been inserted
  kOutOfTolerance  ///< no buffered pose lies within the tolerance of the requested stamp
};

/// The result of PoseBuffer::lookup.
struct PoseLookup {
  PoseLookupError error = PoseLookupError::kNone;
  std::string message;  ///< reason, with the stamps involved; empty when found
  StampedPose pose;     ///< the (interpolated) pose at the requested stamp when ok()

  bool ok() const { return error == PoseLookupError::kNone; }
};

/// Buffered odometry with interpolation.
///
/// lookup(t, tol) answers, for t between two buffered poses a (t_a <= t) and b (t_b >= t):
///   s = (t - t_a) / (t_b - t_a),  p(t) = (1 - s) p_a + s p_b,  q(t) = slerp(q_a, q_b, s)
/// provided min(t - t_a, t_b - t) <= tol (some measured pose is close to t). Slerp takes the
/// short way round, so yaw 179 deg -> -179 deg passes through 180 deg, not through 0.
/// Outside the buffered span the nearest end pose is returned (held, not extrapolated) when
/// it is within tol of t; otherwise, and when the buffer is empty, the lookup fails.
/// Not thread-safe: a node whose odometry and cloud callbacks run on different threads
/// guards it with a mutex.
class PoseBuffer {
 public:
  struct Parameters {
    /// How much history is kept behind the newest pose, seconds. Default 5.0, range (0, 3600].
    /// Must exceed the worst cloud latency (Ouster: scan time + transport, ~0.1-0.2 s).
    double history_s = 5.0;
    /// Hard cap on stored poses (memory bound at high odometry rates). Default 2000,
    /// range [2, 1e6]. 5 s of 200 Hz odometry is 1000 poses.
    std::size_t max_poses = 2000;

    /// Checks the rows of poseBufferSchema() (perception/parameter_schema.hpp).
    /// @throws parameters::ParameterValueError naming the first parameter out of range.
    void validate() const;
  };

  PoseBuffer();
  explicit PoseBuffer(const Parameters& parameters);

  /// Inserts a pose; out-of-order stamps go to their place and an equal stamp replaces the
  /// stored pose. Poses older than newest - history_s are dropped. A stamp older than
  /// newest - history_s is a jump back in time (simulation or bag restart): the buffer is
  /// cleared and restarts from this pose.
  /// @throws std::invalid_argument if the position is not finite or the quaternion is not
  ///         finite or has norm far from 1 (|norm - 1| > 1e-3); it is normalised otherwise.
  void insert(const StampedPose& pose);

  /// The pose at stamp_ns; see the class comment. @pre tolerance_ns >= 0 (throws otherwise).
  PoseLookup lookup(std::int64_t stamp_ns, std::int64_t tolerance_ns) const;

  std::size_t size() const { return poses_.size(); }
  bool empty() const { return poses_.empty(); }
  void clear() { poses_.clear(); }

 private:
  Parameters parameters_;
  std::deque<StampedPose> poses_;  // sorted by stamp_ns, strictly increasing
};

/// A unit quaternion from roll, pitch, yaw (radians; R = Rz(yaw) Ry(pitch) Rx(roll), as tf2).
Eigen::Quaterniond quaternionFromRpy(double roll, double pitch, double yaw);

}  // namespace orchard_nav::perception
