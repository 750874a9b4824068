// The cost J = lambda_s J_s + lambda_c J_c + lambda_k J_k of "Smooth-Planner: a robust
// gradient-based local trajectory planning method for non-holonomic orchard robots" (paper eq. 5),
// one small class per term. Every term is a function of the control points Q (2 x N, one column
// each); evaluate() returns the term's value and, when `grad` is not null, ADDS dJ/dQ to *grad.
//
// With V_i = (Q_{i+1} - Q_i) / dt and A_i = (V_{i+1} - V_i) / dt (paper eq. 1):
//   J_s = sum_{i=0}^{N-3} ||A_i||^2                                           (eq. 6)
//   J_c = sum_{i in C_obs} d_i^3,  d_i = ||Q_i - p_i||                           (eq. 3, 7)
//   J_k = sum_{i=0}^{N-2} lambda_v g(V_i, v_max) + sum_{i=0}^{N-3} lambda_a g(A_i, a_max) (eq. 8)
//   g(x, l) = (||x||^2 - l^2)^2 if ||x|| > l, else 0                           (eq. 9)
// Extension (not in the paper): J_kappa = sum_i g_s(kappa_i, kappa_max) with kappa_i the Menger
// curvature of (Q_{i-1}, Q_i, Q_{i+1}) and g_s(k, l) = (k^2 - l^2)^2 if k > l.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "orchard_nav/planner/clearance_cost.hpp"

namespace orchard_nav::planner {

/// g(x, l) of eq. 9; if grad is not null it receives dg/dx = 4 (||x||^2 - l^2) x (or 0).
double feasibilityPenalty(const Eigen::Vector2d& x, double limit, Eigen::Vector2d* grad);

/// J_s. @pre knot_interval > 0.
class SmoothnessCost {
 public:
  explicit SmoothnessCost(double knot_interval);
  double evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const;

 private:
  double dt_;
};

/// A colliding control point index i in C_obs and its anchor p_i on the guiding path tau.
struct CollisionAnchor {
  int index = 0;
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
};

/// J_c. Its gradient for Q_i is 3 d_i (Q_i - p_i) = -3 d_i v_i with v_i = p_i - Q_i (eq. 4).
class CollisionCost {
 public:
  /// @pre each index is in range of the control points later evaluated (checked on evaluate).
  explicit CollisionCost(std::vector<CollisionAnchor> anchors);
  double evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const;
  const std::vector<CollisionAnchor>& anchors() const { return anchors_; }

 private:
  std::vector<CollisionAnchor> anchors_;
};

/// J_k (the lambda_v, lambda_a weights are inside the term, as in eq. 8).
class FeasibilityCost {
 public:
  /// @pre knot_interval, max_speed, max_acceleration > 0; weights >= 0.
  FeasibilityCost(double knot_interval, double max_speed, double max_acceleration,
                  double lambda_velocity, double lambda_acceleration);
  double evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const;

 private:
  double dt_, vmax_, amax_, lambda_v_, lambda_a_;
};

/// Extension J_kappa on the control polygon (switch off with weight 0 in TrajectoryCost).
/// Triples with a side shorter than 1e-6 m (coincident points, e.g. a stopping end) are skipped.
class CurvatureCost {
 public:
  /// @pre max_curvature > 0.
  explicit CurvatureCost(double max_curvature);
  double evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const;
  /// Menger curvature 4 area / (a b c) of the triangle (q0, q1, q2); 0 if degenerate.
  static double mengerCurvature(const Eigen::Vector2d& q0, const Eigen::Vector2d& q1,
                                const Eigen::Vector2d& q2);

 private:
  double kmax_;
};

/// Extension (not in the paper): J_path = sum_{i not in C_obs} ||Q_i - r_i||^2, attraction of the
/// control points that have no anchor to the initial trajectory Phi_0 built on the task path, so
/// that after an obstacle the plan returns to the path instead of drifting back over the whole
/// horizon (the paper's J_s alone is indifferent to where a straight segment lies).
class PathAttractionCost {
 public:
  /// @param reference r_i, one column per control point; @param attracted whether index i is
  ///        attracted (same length, or empty for none).
  PathAttractionCost(Eigen::Matrix2Xd reference, std::vector<bool> attracted);
  /// @pre q has as many columns as the reference (throws std::invalid_argument).
  double evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const;

 private:
  Eigen::Matrix2Xd reference_;
  std::vector<bool> attracted_;
};

/// Weights of the total cost.
struct CostWeights {
  double smoothness = 1.0;   ///< lambda_s
  double collision = 1.0;    ///< lambda_c
  double feasibility = 1.0;  ///< lambda_k
  double curvature = 0.0;    ///< extension weight; 0 = off (the paper's form)
  double path = 0.0;         ///< extension weight of J_path; 0 = off (the paper's form)
  double clearance = 0.0;    ///< extension weight of J_o (clearance_cost.hpp); 0 = off
};

/// J = lambda_s J_s + lambda_c J_c + lambda_k J_k (+ lambda_kappa J_kappa + lambda_p J_path
///     + lambda_o J_o).
class TrajectoryCost {
 public:
  TrajectoryCost(SmoothnessCost smoothness, CollisionCost collision, FeasibilityCost feasibility,
                 CurvatureCost curvature, CostWeights weights,
                 PathAttractionCost path = PathAttractionCost(Eigen::Matrix2Xd(), {}),
                 const ClearanceCost* clearance = nullptr);
  /// @pre grad, if given, has the shape of q; it is overwritten (not added to).
  double evaluate(const Eigen::Matrix2Xd& q, Eigen::Matrix2Xd* grad) const;

 private:
  SmoothnessCost smoothness_;
  CollisionCost collision_;
  FeasibilityCost feasibility_;
  CurvatureCost curvature_;
  CostWeights w_;
  PathAttractionCost path_;
  const ClearanceCost* clearance_;  // not owned; null: J_o off whatever the weight
  mutable Eigen::Matrix2Xd scratch_;
};

}  // namespace orchard_nav::planner
