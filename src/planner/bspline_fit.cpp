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
      const Eigen::MatrixXd& basis = uniformBasisMatrix(p);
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

namespace {

/// The normal equations' matrix H = A^T A + w_r R^T R, and each target's segment and basis
/// weights (the rows of A), depend only on the target times, the number of control points, the
/// degree, dt and whether the end is fixed; the data (target positions, boundary states) enter
/// only the right-hand side. A replan fits twice (Phi_0, the hot start) with the same times cycle
/// after cycle while the robot drives at the path's speed, so a thread keeps the systems of its
/// last kCachedFitSystems fits, inverted, and a fit with equal structure and times (within
/// kSameTime) only assembles the right-hand side and multiplies: the same result as a fresh fit
/// (the same inverse) without the assembly of H and its factorisation.
constexpr std::size_t kCachedFitSystems = 2;
constexpr double kSameTime = 1e-12;

struct FitSystem {
  int control_points = 0;
  int degree = 0;
  double dt = 0.0;
  bool fixed_end = false;
  bool complete = false;
  std::vector<double> times;
  /// Per target: the segment j (its control points are Q_j..Q_{j+p}) and p + 1 basis weights.
  std::vector<int> segment;
  std::vector<double> weights;
  /// H^-1, from its LDLT factorisation once per system: each fit then solves by one
  /// n_free x n_free times n_free x 2 product.
  Eigen::MatrixXd inverse;

  bool matches(const std::vector<FitTarget>& targets, int n, int p, double knot_interval,
               bool end) const {
    if (!complete || n != control_points || p != degree || knot_interval != dt ||
        end != fixed_end || targets.size() != times.size()) {
      return false;
    }
    for (std::size_t k = 0; k < targets.size(); ++k) {
      if (!(std::abs(targets[k].t - times[k]) <= kSameTime)) return false;
    }
    return true;
  }
};

/// The thread's cached systems, most recently used first.
std::vector<FitSystem>& cachedFitSystems() {
  thread_local std::vector<FitSystem> systems;
  return systems;
}

}  // namespace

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

  const double duration = (n - p) * dt;
  for (const FitTarget& target : targets) {
    if (!std::isfinite(target.t) || !target.position.allFinite() || target.t < -1e-9 ||
        target.t > duration + 1e-9) {
      throw std::invalid_argument("fitUniformBSpline: target outside [0, duration] or not finite");
    }
  }

  std::vector<FitSystem>& cache = cachedFitSystems();
  auto hit = std::find_if(cache.begin(), cache.end(), [&](const FitSystem& s) {
    return s.matches(targets, n, p, dt, end.has_value());
  });
  const bool reuse = hit != cache.end();
  if (reuse) {
    std::rotate(cache.begin(), hit, hit + 1);
  } else {
    if (cache.size() < kCachedFitSystems) cache.emplace_back();
    std::rotate(cache.begin(), cache.end() - 1, cache.end());
  }
  FitSystem& system = cache.front();

  Eigen::MatrixXd h;
  if (!reuse) {
    system.control_points = n;
    system.degree = p;
    system.dt = dt;
    system.fixed_end = end.has_value();
    system.complete = false;  // matches nothing until its inverse is in place (below)
    system.times.clear();
    system.segment.resize(targets.size());
    system.weights.resize(targets.size() * (p + 1));
    const Eigen::MatrixXd& basis = uniformBasisMatrix(p);
    double powers[8];
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const double x = std::clamp(targets[k].t, 0.0, duration) / dt;
      const int j = std::clamp(static_cast<int>(std::floor(x)), 0, n - p - 1);
      const double u = std::clamp(x - j, 0.0, 1.0);
      powers[0] = 1.0;
      for (int i = 1; i <= p; ++i) powers[i] = powers[i - 1] * u;
      system.segment[k] = j;
      for (int c = 0; c <= p; ++c) {
        double w = 0.0;
        for (int i = 0; i <= p; ++i) w += basis(i, c) * powers[i];
        system.weights[k * (p + 1) + c] = w;
      }
    }
    h = Eigen::MatrixXd::Zero(n_free, n_free);
  }
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n_free, 2);
  // Accumulates the normal equations of one residual row sum_k c[k] Q_{idx[k]} - y (plain
  // arrays: this runs for every target and regulariser row of every fit, twice per replan); H
  // only when it is not cached.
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
      if (reuse) continue;
      for (int b = 0; b < count; ++b) {
        const int jj = idx[b];
        if (jj < first_free || jj >= end_free) continue;
        h(i - first_free, jj - first_free) += weight * c[a] * c[b];
      }
    }
  };

  int idx[8];
  for (std::size_t k = 0; k < targets.size(); ++k) {
    for (int c = 0; c <= p; ++c) idx[c] = system.segment[k] + c;
    addRow(idx, &system.weights[k * (p + 1)], p + 1, targets[k].position, 1.0);
  }
  const double second_difference[3] = {1.0, -2.0, 1.0};
  for (int i = 1; i + 1 < n; ++i) {
    const int rows[3] = {i - 1, i, i + 1};
    addRow(rows, second_difference, 3, Eigen::Vector2d::Zero(), kRegulariserWeight);
  }
  if (!reuse) {
    system.inverse = h.ldlt().solve(Eigen::MatrixXd::Identity(n_free, n_free));
    system.times.reserve(targets.size());
    for (const FitTarget& target : targets) system.times.push_back(target.t);
    system.complete = true;
  }
  q.middleCols(first_free, n_free).noalias() = system.inverse.lazyProduct(g).transpose();
  return UniformBSpline(q, p, dt);
}

}  // namespace orchard_nav::planner
