// The pairing of a waypoint list (geometry_msgs/PoseArray) with its speeds
// (std_msgs/Float32MultiArray, one per pose) that the planner and the track controller both
// follow: the newest message of each half is kept, and a pair is formed, and used once, when the
// two have the same length. Topic names stay with the node that subscribes (this class has none);
// no DDS entity, so it is tested on its own (test/components/waypoint_pairing_test.cpp).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <utility>

#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::components {

class WaypointPairing {
 public:
  using Poses = std::shared_ptr<const geometry_msgs::msg::PoseArray>;
  using Speeds = std::shared_ptr<const std_msgs::msg::Float32MultiArray>;

  struct Pair {
    Poses poses;
    Speeds speeds;
  };

  /// Keeps `poses` as the newest waypoint list, replacing one not yet paired.
  void setPoses(Poses poses) { poses_ = std::move(poses); }
  /// Keeps `speeds` as the newest speed list, replacing one not yet paired.
  void setSpeeds(Speeds speeds) { speeds_ = std::move(speeds); }
  /// Forgets a half that was refused (so an older one is not paired with the next other half).
  void clearPoses() { poses_.reset(); }
  void clearSpeeds() { speeds_.reset(); }
  void clear() {
    poses_.reset();
    speeds_.reset();
  }

  /// Whether both halves are here with different lengths: the caller warns, and the halves
  /// wait for a matching one.
  bool mismatched() const {
    return poses_ && speeds_ && poses_->poses().size() != speeds_->data().size();
  }
  std::size_t poseCount() const { return poses_ ? poses_->poses().size() : 0; }
  std::size_t speedCount() const { return speeds_ ? speeds_->data().size() : 0; }

  /// The pair when both halves are here with the same length; taking it forgets both, so a new
  /// pair needs both messages again. std::nullopt otherwise (nothing is forgotten).
  std::optional<Pair> take() {
    if (!poses_ || !speeds_ || mismatched()) return std::nullopt;
    Pair pair{std::move(poses_), std::move(speeds_)};
    clear();
    return pair;
  }

 private:
  Poses poses_;
  Speeds speeds_;
};

}  // namespace orchard_nav::components
