#include "orchard_nav/planner/bspline_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace orchard_nav::planner {
namespace {

constexpr double kRegulariserWeight = 1e-6;

/// Row r: weights of Q_j..Q_{j+p} in d^r p / du^r at local parameter u.
Eigen::MatrixXd derivativeWeights(const Eigen::MatrixXd& basis, int degree, double u) {
  Eigen::MatrixXd w(degree + 1, degree + 1);
  for (int r = 0; r <= degree; ++r) {
    Eigen::VectorXd powers = Eigen::VectorXd::Zero(degree + 1);
    double fall = 1.0;
    for (int i = r; i <= degree; ++i) {
      fall = 1.0;
      for (int m = 0; m < r; ++m) fall *= (i - m);
      powers(i) = fall * std::pow(u, i - r);
    }
    w.row(r) = (basis.transpose() * powers).transpose();
  }
  return w;
}

Eigen::Matrix<double, Eigen::Dynamic, 2> stateRhs(const BoundaryState& s, int degree, double dt) {
  Eigen::Matrix<double, Eigen::Dynamic, 2> rhs =
      Eigen::Matrix<double, Eigen::Dynamic, 2>::Zero(degree, 2);
  rhs.row(0) = s.position.transpose();
  rhs.row(1) = (s.velocity * dt).transpose();
  if (degree >= 3) rhs.row(2) = (s.acceleration * dt * dt).transpose();
  return rhs;
}

void checkState(const BoundaryState& s, int degree, double dt) {
  if (degree < 2 || degree > 7) throw std::invalid_argument("boundary state: degree in [2, 7]");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("boundary state: dt > 0");
  if (!s.position.allFinite() || !s.velocity.allFinite() || !s.acceleration.allFinite()) {
    throw std::invalid_argument("boundary state must be finite");
  }
}

/// The inverses of the p x p blocks that map Q_0..Q_{p-1} (start, u = 0) and Q_{N-p}..Q_{N-1}
/// (end, u = 1) to the derivatives 0..p-1 times dt^r. They depend on the degree only (dt scales
/// the right-hand side), so each is inverted once (full-pivot LU) instead of on every replan.
struct BoundaryInverses {
  Eigen::MatrixXd start_inverse;
  Eigen::MatrixXd end_inverse;
};

const BoundaryInverses& boundarySolve(int degree) {
  static const std::vector<BoundaryInverses> kByDegree = [] {
    std::vector<BoundaryInverses> table(8);
    for (int p = 2; p <= 7; ++p) {
      const Eigen::MatrixXd basis = uniformBasisMatrix(p);
      // Derivatives 0..p-1 at u = 0 do not involve Q_p, those at u = 1 not the first point of
      // the last segment: the p x p blocks are invertible.
      const Eigen::MatrixXd at_start = derivativeWeights(basis, p, 0.0).topLeftCorner(p, p);
      const Eigen::MatrixXd at_end = derivativeWeights(basis, p, 1.0).topRightCorner(p, p);
      table[p] = {at_start.fullPivLu().inverse(), at_end.fullPivLu().inverse()};
    }
    return table;
  }();
  return kByDegree[degree];
}

}  // namespace

Eigen::Matrix2Xd startControlPoints(const BoundaryState& s, int degree, double dt) {
  checkState(s, degree, dt);
  return (boundarySolve(degree).start_inverse * stateRhs(s, degree, dt)).transpose();
}

Eigen::VectorXd startAccelerationWeights(int degree, double dt) {
  checkState(BoundaryState{}, degree, dt);
  if (degree < 3) return Eigen::VectorXd();
  return boundarySolve(degree).start_inverse.col(2) * dt * dt;
}

Eigen::Matrix2Xd endControlPoints(const BoundaryState& s, int degree, double dt) {
  checkState(s, degree, dt);
  return (boundarySolve(degree).end_inverse * stateRhs(s, degree, dt)).transpose();
}

UniformBSpline fitUniformBSpline(const std::vector<FitTarget>& targets, int num_control_points,
                                 int degree, double dt, const BoundaryState& start,
                                 const std::optional<BoundaryState>& end) {
  const int p = degree;
  const int n = num_control_points;
  if (n < p + 1 || (end && n < 2 * p)) {
    throw std::invalid_argument("fitUniformBSpline: too few control points for the boundaries");
  }
  Eigen::Matrix2Xd q = Eigen::Matrix2Xd::Zero(2, n);
  q.leftCols(p) = startControlPoints(start, p, dt);
  if (end) q.rightCols(p) = endControlPoints(*end, p, dt);

  const int first_free = p;
  const int end_free = end ? n - p : n;  // exclusive
  const int n_free = end_free - first_free;
  if (n_free <= 0) return UniformBSpline(q, p, dt);

  const Eigen::MatrixXd basis = uniformBasisMatrix(p);
  const double duration = (n - p) * dt;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n_free, n_free);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n_free, 2);
  // Accumulates the normal equations of one residual row sum_k c[k] Q_{idx[k]} - y (plain arrays:
  // this runs for every target and regulariser row of every fit, twice per replan).
  auto addRow = [&](const int* idx, const double* c, int count, const Eigen::Vector2d& y,
                    double weight) {
    Eigen::Vector2d rhs = y;
    for (int k = 0; k < count; ++k) {
      if (idx[k] < first_free || idx[k] >= end_free) rhs -= c[k] * q.col(idx[k]);
    }
    for (int a = 0; a < count; ++a) {
      const int i = idx[a];
      if (i < first_free || i >= end_free) continue;
      g.row(i - first_free) += weight * c[a] * rhs.transpose();
      for (int b = 0; b < count; ++b) {
        const int jj = idx[b];
        if (jj < first_free || jj >= end_free) continue;
        h(i - first_free, jj - first_free) += weight * c[a] * c[b];
      }
    }
  };

  int idx[8];
  double coeff[8];
  double powers[8];
  for (const FitTarget& target : targets) {
    if (!std::isfinite(target.t) || !target.position.allFinite() || target.t < -1e-9 ||
        target.t > duration + 1e-9) {
      throw std::invalid_argument("fitUniformBSpline: target outside [0, duration] or not finite");
    }
    const double x = std::clamp(target.t, 0.0, duration) / dt;
    const int j = std::clamp(static_cast<int>(std::floor(x)), 0, n - p - 1);
    const double u = std::clamp(x - j, 0.0, 1.0);
    powers[0] = 1.0;
    for (int i = 1; i <= p; ++i) powers[i] = powers[i - 1] * u;
    for (int k = 0; k <= p; ++k) {
      double w = 0.0;
      for (int i = 0; i <= p; ++i) w += basis(i, k) * powers[i];
      idx[k] = j + k;
      coeff[k] = w;
    }
    addRow(idx, coeff, p + 1, target.position, 1.0);
  }
  const double second_difference[3] = {1.0, -2.0, 1.0};
  for (int i = 1; i + 1 < n; ++i) {
    const int rows[3] = {i - 1, i, i + 1};
    addRow(rows, second_difference, 3, Eigen::Vector2d::Zero(), kRegulariserWeight);
  }
  const Eigen::MatrixXd sol = h.ldlt().solve(g);
  q.middleCols(first_free, n_free) = sol.transpose();
  return UniformBSpline(q, p, dt);
}

}  // namespace orchard_nav::planner
