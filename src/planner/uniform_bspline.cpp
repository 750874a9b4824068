#include "orchard_nav/planner/uniform_bspline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard_nav::planner {
namespace {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

double factorial(int n) {
  double r = 1.0;
  for (int i = 2; i <= n; ++i) r *= i;
  return r;
}

}  // namespace

namespace {

Eigen::MatrixXd computeBasisMatrix(int p) {
  Eigen::MatrixXd m(p + 1, p + 1);
  // Qin (2000): m_ij = C(p, i) / p! * sum_{s=j}^{p} (-1)^(s-j) C(p+1, s-j) (p-s)^(p-i).
  for (int i = 0; i <= p; ++i) {
    for (int j = 0; j <= p; ++j) {
      double sum = 0.0;
      for (int s = j; s <= p; ++s) {
        const double sign = ((s - j) % 2 == 0) ? 1.0 : -1.0;
        sum += sign * binomial(p + 1, s - j) * std::pow(static_cast<double>(p - s), p - i);
      }
      m(i, j) = binomial(p, i) / factorial(p) * sum;
    }
  }
  return m;
}

}  // namespace

const Eigen::MatrixXd& uniformBasisMatrix(int degree) {
  if (degree < 1 || degree > 7) {
    throw std::invalid_argument("uniformBasisMatrix: degree must be in [1, 7]");
  }
  // Computed once per degree (std::pow sums): every spline and every fit of every replan asks.
  static const std::vector<Eigen::MatrixXd> kByDegree = [] {
    std::vector<Eigen::MatrixXd> table(8);
    for (int p = 1; p <= 7; ++p) table[p] = computeBasisMatrix(p);
    return table;
  }();
  return kByDegree[degree];
}

UniformBSpline::UniformBSpline(Eigen::Matrix2Xd control_points, int degree, double knot_interval)
    : q_(std::move(control_points)), degree_(degree), dt_(knot_interval) {
  if (degree < 1 || degree > 7) {
    throw std::invalid_argument("UniformBSpline: degree must be in [1, 7]");
  }
  if (q_.cols() < degree + 1) {
    throw std::invalid_argument("UniformBSpline: needs at least degree + 1 control points");
  }
  if (!std::isfinite(knot_interval) || knot_interval <= 0.0) {
    throw std::invalid_argument("UniformBSpline: knot_interval must be finite and > 0");
  }
  if (!q_.allFinite()) {
    throw std::invalid_argument("UniformBSpline: control points must be finite");
  }
  // Each segment's polynomial a_0 + a_1 u + ... + a_p u^p, a_i = sum_k M(i, k) Q_{j+k}: every
  // later evaluation (sampling, post-check, fits, hot start) is then a Horner pass instead of a
  // (p + 1) x (p + 1) product.
  const double* basis = uniformBasisMatrix(degree).data();  // column-major (p + 1) x (p + 1)
  const int segments = numSegments();
  coefficients_.setZero(2, static_cast<Eigen::Index>(segments) * (degree + 1));
  double* a = coefficients_.data();
  const double* q = q_.data();
  for (int j = 0; j < segments; ++j) {
    for (int i = 0; i <= degree; ++i) {
      double* a_ji = a + 2 * (static_cast<std::ptrdiff_t>(j) * (degree + 1) + i);
      for (int k = 0; k <= degree; ++k) {
        const double m = basis[k * (degree + 1) + i];
        a_ji[0] += m * q[2 * (j + k)];
        a_ji[1] += m * q[2 * (j + k) + 1];
      }
    }
  }
}

void UniformBSpline::locate(double t, int* segment, double* u) const {
  const double tc = std::clamp(t, 0.0, duration());
  const double x = tc / dt_;
  int j = static_cast<int>(std::floor(x));
  j = std::clamp(j, 0, numSegments() - 1);
  *segment = j;
  *u = std::clamp(x - j, 0.0, 1.0);
}

Eigen::Vector2d UniformBSpline::value(double t) const { return derivative(t, 0); }

Eigen::Vector2d UniformBSpline::derivative(double t, int order) const {
  if (order < 0) throw std::invalid_argument("UniformBSpline::derivative: order must be >= 0");
  if (order > degree_) return Eigen::Vector2d::Zero();
  int j = 0;
  double u = 0.0;
  locate(t, &j, &u);
  // d^r/du^r u^i = i!/(i-r)! u^(i-r), by Horner over the segment's coefficients; chain rule
  // du/dt = 1/dt.
  const double* a = coefficients_.data() + 2 * static_cast<std::ptrdiff_t>(j) * (degree_ + 1);
  double x = 0.0, y = 0.0;
  for (int i = degree_; i >= order; --i) {
    double falling = 1.0;
    for (int m = 0; m < order; ++m) falling *= (i - m);
    x = x * u + falling * a[2 * i];
    y = y * u + falling * a[2 * i + 1];
  }
  double dt_pow = 1.0;
  for (int m = 0; m < order; ++m) dt_pow *= dt_;
  return Eigen::Vector2d(x, y) / dt_pow;
}

void UniformBSpline::positionAndVelocity(double t, Eigen::Vector2d* position,
                                         Eigen::Vector2d* velocity) const {
  int j = 0;
  double u = 0.0;
  locate(t, &j, &u);
  const double* a = coefficients_.data() + 2 * static_cast<std::ptrdiff_t>(j) * (degree_ + 1);
  double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
  for (int i = degree_; i >= 0; --i) {
    x = x * u + a[2 * i];
    y = y * u + a[2 * i + 1];
    if (i >= 1) {
      vx = vx * u + i * a[2 * i];
      vy = vy * u + i * a[2 * i + 1];
    }
  }
  *position = Eigen::Vector2d(x, y);
  *velocity = Eigen::Vector2d(vx, vy) / dt_;
}

Eigen::Vector2d UniformBSpline::segmentValue(int segment, double u) const {
  const double* a = coefficients_.data() + 2 * static_cast<std::ptrdiff_t>(segment) * (degree_ + 1);
  double x = 0.0, y = 0.0;
  for (int i = degree_; i >= 0; --i) {
    x = x * u + a[2 * i];
    y = y * u + a[2 * i + 1];
  }
  return {x, y};
}

double UniformBSpline::speedBound() const {
  double vmax = 0.0;
  for (int i = 0; i + 1 < numControlPoints(); ++i) {
    vmax = std::max(vmax, (q_.col(i + 1) - q_.col(i)).norm());
  }
  return vmax / dt_;
}

std::vector<double> UniformBSpline::timesByStep(double step) const {
  if (!(step > 0.0)) throw std::invalid_argument("timesByStep: step must be > 0");
  std::vector<double> times;
  const double total = duration();
  const int n = static_cast<int>(std::floor(total / step));
  times.reserve(n + 2);
  for (int k = 0; k <= n; ++k) times.push_back(k * step);
  if (total - times.back() > 1e-9) times.push_back(total);
  return times;
}

std::vector<double> UniformBSpline::timesByArcLength(double spacing) const {
  if (!(spacing > 0.0)) throw std::invalid_argument("timesByArcLength: spacing must be > 0");
  const double total = duration();
  // Chords of half the spacing: the chord-for-arc error is ~chord^3 kappa^2 / 24 (2e-5 m at
  // kappa = 2 1/m), far below what a tracker resolves.
  const double chord = spacing / 2.0;
  const int substeps = std::max(4, static_cast<int>(std::ceil(speedBound() * dt_ / chord)));
  const double h = dt_ / substeps;
  const int steps = numSegments() * substeps;

  std::vector<double> times{0.0};
  double s = 0.0;
  double next = spacing;
  Eigen::Vector2d prev = value(0.0);
  for (int k = 1; k <= steps; ++k) {
    const double t = std::min(k * h, total);
    // Segment and u by counting (no locate per chord): substep k lies on segment (k - 1) /
    // substeps.
    const int j = (k - 1) / substeps;
    const Eigen::Vector2d cur = segmentValue(j, static_cast<double>(k - j * substeps) / substeps);
    const double ds = (cur - prev).norm();
    while (ds > 0.0 && s + ds >= next) {
      const double frac = (next - s) / ds;  // linear in the chord, exact to O(chord^2)
      times.push_back(t - h + frac * h);
      next += spacing;
    }
    s += ds;
    prev = cur;
  }
  if (total - times.back() > 1e-9) times.push_back(total);
  return times;
}

}  // namespace orchard_nav::planner
