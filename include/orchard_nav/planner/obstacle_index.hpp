// Nearest-obstacle distance d_obs(q) in the plane over the obstacle cloud projected to (x, y),
// answered by a k-d tree (nanoflann, kept out of this header).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace orchard_nav::planner {

class ObstacleIndex {
 public:
  ObstacleIndex();
  ~ObstacleIndex();
  ObstacleIndex(ObstacleIndex&&) noexcept;
  ObstacleIndex& operator=(ObstacleIndex&&) noexcept;
  ObstacleIndex(const ObstacleIndex&) = delete;
  ObstacleIndex& operator=(const ObstacleIndex&) = delete;

  /// Replaces the indexed points. @pre every point finite (throws std::invalid_argument).
  void build(std::vector<Eigen::Vector2d> points);

  bool empty() const;
  const std::vector<Eigen::Vector2d>& points() const;

  /// Queries are taken in a frame translated by `offset` from the points' frame: q stands for
  /// the point q + offset, and a nearest point is returned as o_k - offset. Lets one index built
  /// per cloud (planning frame) serve every replan in the robot-centred frame. Default zero.
  void setQueryOffset(const Eigen::Vector2d& offset) { offset_ = offset; }
  const Eigen::Vector2d& queryOffset() const { return offset_; }

  /// min_k ||q + offset - o_k||, or +infinity when there are no points.
  double nearestDistance(const Eigen::Vector2d& q) const;

  /// The same, and the nearest point o_k - offset in *nearest (left unchanged when there are no
  /// points).
  double nearestDistance(const Eigen::Vector2d& q, Eigen::Vector2d* nearest) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
};

}  // namespace orchard_nav::planner
