// Planar uniform B-spline (the trajectory representation of "Smooth-Planner: a robust
// gradient-based local trajectory planning method for non-holonomic orchard robots").
//
// With control points Q_0..Q_{N-1}, degree p and knot interval dt, the curve is defined on
// t in [0, (N - p) dt]. On segment j = floor(t / dt) with u = t / dt - j in [0, 1]:
//     p(t) = [1 u u^2 ... u^p] M [Q_j ... Q_{j+p}]^T
// where M is the (p+1)x(p+1) uniform basis matrix (Qin 2000). Derivatives are linear in the
// control points; the r-th derivative is itself a uniform B-spline of degree p - r whose control
// points are the r-th finite differences of Q divided by dt^r (paper eq. 1: V_i, A_i), so the
// curve and each derivative lie in the convex hull of their control points.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace orchard_nav::planner {

/// Uniform basis matrix M of degree p: row i multiplies u^i, column k multiplies Q_{j+k}.
/// @pre 1 <= degree <= 7.
const Eigen::MatrixXd& uniformBasisMatrix(int degree);

class UniformBSpline {
 public:
  /// @pre 1 <= degree <= 7, control_points.cols() >= degree + 1, all finite,
  ///      knot_interval finite and > 0. Violations throw std::invalid_argument.
  UniformBSpline(Eigen::Matrix2Xd control_points, int degree, double knot_interval);

  int degree() const { return degree_; }
  double knotInterval() const { return dt_; }
  const Eigen::Matrix2Xd& controlPoints() const { return q_; }
  int numControlPoints() const { return static_cast<int>(q_.cols()); }
  int numSegments() const { return numControlPoints() - degree_; }
  /// (N - p) dt [s].
  double duration() const { return numSegments() * dt_; }

  /// p(t); t is clamped to [0, duration()].
  Eigen::Vector2d value(double t) const;
  /// d^order p / dt^order at t (clamped); order 0 is value(t). @pre order >= 0.
  Eigen::Vector2d derivative(double t, int order) const;

  /// p(t) and p'(t) at once (one segment lookup); t is clamped to [0, duration()].
  void positionAndVelocity(double t, Eigen::Vector2d* position, Eigen::Vector2d* velocity) const;

  /// max_i ||Q_{i+1} - Q_i|| / dt: an upper bound of the speed ||p'(t)|| on the whole curve
  /// (convex-hull property of the derivative spline).
  double speedBound() const;

  /// Times 0, step, 2 step, ..., with duration() always last. @pre step > 0.
  std::vector<double> timesByStep(double step) const;
  /// Times at which the arc length reaches 0, spacing, 2 spacing, ..., plus duration() last.
  /// Arc length is integrated with chords no longer than spacing / 2. @pre spacing > 0.
  std::vector<double> timesByArcLength(double spacing) const;

 private:
  /// Segment index and local parameter u in [0, 1] of time t (clamped).
  void locate(double t, int* segment, double* u) const;
  /// p on `segment` at local parameter u in [0, 1].
  Eigen::Vector2d segmentValue(int segment, double u) const;

  Eigen::Matrix2Xd q_;
  int degree_;
  double dt_;
  /// Column j (p + 1) + i: the coefficient a_i of u^i on segment j.
  Eigen::Matrix2Xd coefficients_;
};

}  // namespace orchard_nav::planner
