// Extension (not in "Smooth-Planner: a robust gradient-based local trajectory planning method for
// non-holonomic orchard robots"; docs/design.md section 4 invites "EGO-style one-sided clearance"):
// a penalty on the curve itself coming closer than a clearance d_c to the obstacle cloud,
//
//   J_o = (1/S) sum_{j=0}^{N-p-1} sum_{s=0}^{S-1} h(d_obs(c(t_js))),   t_js = (j + s/S) dt,
//   h(d) = (d_c - d)^3 for d < d_c, else 0,
//
// with c(t) = sum_k b_k(u) Q_{j+k} the B-spline on segment j (b_k the uniform basis weights),
// d_obs the distance to the nearest obstacle point o and its gradient (c - o) / d_obs, so
//
//   dJ_o/dQ_{j+k} = (1/S) sum_s -3 (d_c - d)^2 b_k(u_s) (c - o) / d.
//
// Why: the paper's J_c pulls only the control points that collide in Phi_0 towards their anchors
// on the A* path; the points next to them are free, and the curve between an anchored point and
// a free one cuts the corner of the obstacle (most often its far corner, where J_path pulls the
// free points back to the task path). Measured on the curve, J_o pushes exactly the part that
// comes too close, on the side it is already on (one-sided: it never decides the side, the
// guiding path does). The optimiser stays map-free: it queries the obstacle cloud (k-d tree),
// not a grid. The 1/S factor makes J_o an approximation of (1/dt) times the time integral of h,
// independent of the sampling density.
#pragma once

#include <Eigen/Core>

#include "orchard_nav/planner/obstacle_index.hpp"

namespace orchard_nav::planner {

class ClearanceCost {
 public:
  /// @param obstacles the cloud, in the frame of the control points; must outlive this object.
  /// @param degree p of the B-spline, @param clearance d_c [m], @param samples_per_segment S.
  /// @pre 1 <= degree <= 7, clearance > 0, samples_per_segment >= 1 (throws
  ///      std::invalid_argument otherwise).
  ClearanceCost(const ObstacleIndex& obstacles, int degree, double clearance,
                int samples_per_segment = 4);

  /// J_o of the curve with control points q (>= degree + 1 columns); adds dJ_o/dQ to *grad.
  double evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const;

  double clearance() const { return clearance_; }

 private:
  const ObstacleIndex* obstacles_;
  int degree_;
  double clearance_;
  int samples_;
  Eigen::MatrixXd weights_;  // (degree + 1) x S: b_k(u_s)
};

}  // namespace orchard_nav::planner
