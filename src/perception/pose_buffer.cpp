#include "orchard_nav/perception/pose_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "orchard_nav/perception/parameter_schema.hpp"

namespace orchard_nav::perception {

Eigen::Isometry3d StampedPose::transform() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = orientation.toRotationMatrix();
  t.translation() = position;
  return t;
}

Eigen::Quaterniond quaternionFromRpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

void PoseBuffer::Parameters::validate() const { poseBufferSchema().validate(*this); }

PoseBuffer::PoseBuffer() : PoseBuffer(Parameters{}) {}

PoseBuffer::PoseBuffer(const Parameters& parameters) : parameters_(parameters) {
  parameters_.validate();
}

void PoseBuffer::insert(const StampedPose& pose) {
  if (!pose.position.allFinite()) {
    throw std::invalid_argument("PoseBuffer::insert: position must be finite");
  }
  const Eigen::Vector4d q = pose.orientation.coeffs();
  if (!q.allFinite() || std::fabs(q.norm() - 1.0) > 1e-3) {
    throw std::invalid_argument("PoseBuffer::insert: orientation must be a finite unit quaternion");
  }
  StampedPose stored = pose;
  stored.orientation.normalize();

  const auto history_ns = static_cast<std::int64_t>(parameters_.history_s * 1e9);
  if (!poses_.empty() && static_cast<long double>(stored.stamp_ns) <
                             static_cast<long double>(poses_.back().stamp_ns) - history_ns) {
    // Time jumped back by more than the history (simulation or bag restarted): the stored
    // poses belong to another timeline, and keeping them would make the new ones look stale.
    poses_.clear();
  }

  const auto at =
      std::lower_bound(poses_.begin(), poses_.end(), stored.stamp_ns,
                       [](const StampedPose& p, std::int64_t stamp) { return p.stamp_ns < stamp; });
  if (at != poses_.end() && at->stamp_ns == stored.stamp_ns) {
    *at = stored;
  } else {
    poses_.insert(at, stored);
  }

  const std::int64_t oldest_kept = poses_.back().stamp_ns - history_ns;
  while (poses_.size() > 1 &&
         (poses_.front().stamp_ns < oldest_kept || poses_.size() > parameters_.max_poses)) {
    poses_.pop_front();
  }
}

PoseLookup PoseBuffer::lookup(std::int64_t stamp_ns, std::int64_t tolerance_ns) const {
  if (tolerance_ns < 0) {
    throw std::invalid_argument("PoseBuffer::lookup: tolerance_ns must be >= 0");
  }
  PoseLookup result;
  if (poses_.empty()) {
    result.error = PoseLookupError::kEmpty;
    result.message = "no odometry pose received yet";
    return result;
  }
  const auto out_of_tolerance = [&](std::int64_t nearest_ns) {
    std::ostringstream text;
    text << "no pose within " << tolerance_ns * 1e-9 << " s of stamp " << stamp_ns * 1e-9
         << " s (nearest at " << nearest_ns * 1e-9 << " s; buffer spans "
         << poses_.front().stamp_ns * 1e-9 << " .. " << poses_.back().stamp_ns * 1e-9 << " s)";
    result.error = PoseLookupError::kOutOfTolerance;
    result.message = text.str();
    return result;
  };

  const auto after =
      std::lower_bound(poses_.begin(), poses_.end(), stamp_ns,
                       [](const StampedPose& p, std::int64_t stamp) { return p.stamp_ns < stamp; });
  if (after == poses_.end() || after == poses_.begin()) {
    const StampedPose& end = (after == poses_.end()) ? poses_.back() : poses_.front();
    // Stamps from toNanoseconds() differ by < 2^63, but lookup() accepts any int64, so the
    // gap is formed in long double where it cannot overflow.
    const long double gap = std::fabs(static_cast<long double>(stamp_ns) - end.stamp_ns);
    if (gap > static_cast<long double>(tolerance_ns)) {
      return out_of_tolerance(end.stamp_ns);
    }
    result.pose = end;
    result.pose.stamp_ns = stamp_ns;
    return result;
  }
  const StampedPose& b = *after;
  const StampedPose& a = *(after - 1);
  const std::int64_t to_a = stamp_ns - a.stamp_ns;
  const std::int64_t to_b = b.stamp_ns - stamp_ns;
  if (std::min(to_a, to_b) > tolerance_ns) {
    return out_of_tolerance(to_a <= to_b ? a.stamp_ns : b.stamp_ns);
  }
  const double s = static_cast<double>(to_a) / static_cast<double>(b.stamp_ns - a.stamp_ns);
  result.pose.stamp_ns = stamp_ns;
  result.pose.position = (1.0 - s) * a.position + s * b.position;
  result.pose.orientation = a.orientation.slerp(s, b.orientation);
  return result;
}

}  // namespace orchard_nav::perception
