// Uniform B-spline: basis matrix, derivatives, convex hull, arc-length sampling, fitting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "orchard_nav/planner/bspline_fit.hpp"
#include "orchard_nav/planner/trajectory_output.hpp"
#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner {
namespace {

Eigen::Matrix2Xd randomControlPoints(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::Matrix2Xd q(2, n);
  for (int i = 0; i < n; ++i) q.col(i) = Eigen::Vector2d(0.4 * i + u(rng), u(rng));
  return q;
}

TEST(UniformBasisMatrix, CubicMatchesTheTextbookMatrix) {
  // Cubic uniform B-spline basis, e.g. Qin (2000): (1/6)[1 4 1 0; -3 0 3 0; 3 -6 3 0; -1 3 -3 1].
  Eigen::Matrix4d expected;
  expected << 1, 4, 1, 0, -3, 0, 3, 0, 3, -6, 3, 0, -1, 3, -3, 1;
  expected /= 6.0;
  EXPECT_LT((uniformBasisMatrix(3) - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(UniformBasisMatrix, QuadraticMatchesTheTextbookMatrix) {
  // (1/2)[1 1 0; -2 2 0; 1 -2 1].
  Eigen::Matrix3d expected;
  expected << 1, 1, 0, -2, 2, 0, 1, -2, 1;
  expected /= 2.0;
  EXPECT_LT((uniformBasisMatrix(2) - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(UniformBasisMatrix, PartitionOfUnityForEveryDegree) {
  for (int p = 1; p <= 5; ++p) {
    const Eigen::MatrixXd m = uniformBasisMatrix(p);
    // sum_k B_k(u) = 1 for all u  <=>  row 0 sums to 1 and the other rows to 0.
    EXPECT_NEAR(m.row(0).sum(), 1.0, 1e-12) << "degree " << p;
    for (int i = 1; i <= p; ++i) EXPECT_NEAR(m.row(i).sum(), 0.0, 1e-12) << "degree " << p;
  }
}

TEST(UniformBSpline, ConstructorRejectsBadInput) {
  EXPECT_THROW(UniformBSpline(Eigen::Matrix2Xd::Zero(2, 3), 3, 0.5), std::invalid_argument);
  EXPECT_THROW(UniformBSpline(Eigen::Matrix2Xd::Zero(2, 5), 3, 0.0), std::invalid_argument);
  Eigen::Matrix2Xd bad = Eigen::Matrix2Xd::Zero(2, 5);
  bad(0, 2) = NAN;
  EXPECT_THROW(UniformBSpline(bad, 3, 0.5), std::invalid_argument);
}

TEST(UniformBSpline, DerivativesMatchFiniteDifferencesOfSamples) {
  for (int p = 2; p <= 5; ++p) {
    const UniformBSpline s(randomControlPoints(12, 7 + p), p, 0.4);
    const double h = 1e-5;
    for (double t = 0.05; t < s.duration() - 0.05; t += 0.137) {
      const Eigen::Vector2d fd1 = (s.value(t + h) - s.value(t - h)) / (2 * h);
      EXPECT_LT((s.derivative(t, 1) - fd1).norm(), 1e-6 * (1 + fd1.norm())) << "p " << p;
      if (p >= 3) {  // second derivative continuous for p >= 3
        const Eigen::Vector2d fd2 = (s.value(t + h) - 2 * s.value(t) + s.value(t - h)) / (h * h);
        EXPECT_LT((s.derivative(t, 2) - fd2).norm(), 1e-3 * (1 + fd2.norm())) << "p " << p;
      }
    }
  }
}

TEST(UniformBSpline, VelocityEqualsTheDerivativeSplineOfDifferences) {
  // Paper eq. 1: the derivative is the degree p-1 spline of V_i = (Q_{i+1} - Q_i) / dt.
  const Eigen::Matrix2Xd q = randomControlPoints(10, 3);
  const double dt = 0.5;
  const UniformBSpline s(q, 3, dt);
  Eigen::Matrix2Xd v(2, q.cols() - 1);
  for (int i = 0; i + 1 < q.cols(); ++i) v.col(i) = (q.col(i + 1) - q.col(i)) / dt;
  const UniformBSpline ds(v, 2, dt);
  for (double t = 0.0; t <= s.duration(); t += 0.1) {
    EXPECT_LT((s.derivative(t, 1) - ds.value(t)).norm(), 1e-9);
    Eigen::Vector2d position, velocity;
    s.positionAndVelocity(t, &position, &velocity);
    EXPECT_LT((velocity - ds.value(t)).norm(), 1e-9);
    EXPECT_LT((position - s.value(t)).norm(), 1e-12);
  }
}

/// Andrew's monotone chain, counter-clockwise.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (const auto& p : pts) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

TEST(UniformBSpline, EachSegmentLiesInTheConvexHullOfItsControlPoints) {
  const Eigen::Matrix2Xd q = randomControlPoints(9, 11);
  const int p = 3;
  const double dt = 0.5;
  const UniformBSpline s(q, p, dt);
  for (int j = 0; j < s.numSegments(); ++j) {
    std::vector<Eigen::Vector2d> local;
    for (int k = 0; k <= p; ++k) local.push_back(q.col(j + k));
    const auto hull = convexHull(local);
    for (double u = 0.0; u <= 1.0; u += 0.05) {
      const Eigen::Vector2d x = s.value((j + u) * dt);
      for (std::size_t e = 0; e < hull.size(); ++e) {
        const Eigen::Vector2d a = hull[e];
        const Eigen::Vector2d b = hull[(e + 1) % hull.size()];
        const double side = (b - a).x() * (x - a).y() - (b - a).y() * (x - a).x();
        EXPECT_GE(side, -1e-9) << "segment " << j << " u " << u;
      }
    }
  }
}

TEST(UniformBSpline, ArcLengthSamplesAreEvenlySpacedOnAStraightLine) {
  // Control points evenly spaced on a line: p(t) = Q_0 + (1 + t / dt) * step (constant speed).
  Eigen::Matrix2Xd q(2, 8);
  for (int i = 0; i < 8; ++i) q.col(i) = Eigen::Vector2d(0.3 * i, 0.1 * i);
  const UniformBSpline s(q, 3, 0.5);
  const std::vector<double> times = s.timesByArcLength(0.1);
  const double speed = std::hypot(0.3, 0.1) / 0.5;
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    EXPECT_NEAR(times[k], 0.1 * k / speed, 1e-9);
  }
  EXPECT_DOUBLE_EQ(times.back(), s.duration());
}

TEST(BoundaryState, StartAndEndControlPointsReproduceTheState) {
  for (int p = 2; p <= 5; ++p) {
    BoundaryState start{{1.0, -2.0}, {0.6, 0.2}, {0.1, -0.3}};
    BoundaryState end{{9.0, 1.0}, {0.0, 0.5}, {0.0, 0.0}};
    const int n = 2 * p + 3;
    Eigen::Matrix2Xd q = randomControlPoints(n, 5);
    q.leftCols(p) = startControlPoints(start, p, 0.5);
    q.rightCols(p) = endControlPoints(end, p, 0.5);
    const UniformBSpline s(q, p, 0.5);
    EXPECT_LT((s.value(0.0) - start.position).norm(), 1e-12) << p;
    EXPECT_LT((s.derivative(0.0, 1) - start.velocity).norm(), 1e-12) << p;
    EXPECT_LT((s.value(s.duration()) - end.position).norm(), 1e-12) << p;
    EXPECT_LT((s.derivative(s.duration(), 1) - end.velocity).norm(), 1e-12) << p;
    if (p >= 3) {
      EXPECT_LT((s.derivative(0.0, 2) - start.acceleration).norm(), 1e-11) << p;
    }
  }
}

TEST(BoundaryState, CubicStartWithZeroAccelerationIsTheKnownStencil) {
  // Cubic, a = 0: Q_0 = p - v dt, Q_1 = p, Q_2 = p + v dt (from p(0) = (Q0 + 4Q1 + Q2)/6,
  // p'(0) = (Q2 - Q0)/(2 dt), p''(0) = (Q0 - 2Q1 + Q2)/dt^2).
  const Eigen::Matrix2Xd q = startControlPoints({{1.0, 2.0}, {0.6, 0.0}, {0.0, 0.0}}, 3, 0.5);
  EXPECT_LT((q.col(0) - Eigen::Vector2d(0.7, 2.0)).norm(), 1e-12);
  EXPECT_LT((q.col(1) - Eigen::Vector2d(1.0, 2.0)).norm(), 1e-12);
  EXPECT_LT((q.col(2) - Eigen::Vector2d(1.3, 2.0)).norm(), 1e-12);
}

TEST(Fit, StraightPathIsReproducedExactly) {
  // Constant velocity along a line is a cubic B-spline, so the fit error must vanish.
  const Eigen::Vector2d v(0.48, 0.36);  // 0.6 m/s
  const double dt = 0.5;
  const int n = 20;
  const double duration = (n - 3) * dt;
  std::vector<FitTarget> targets;
  for (double t = 0.0; t <= duration + 1e-9; t += 0.1) targets.push_back({t, v * t});
  const UniformBSpline s = fitUniformBSpline(targets, n, 3, dt, {{0, 0}, v, {0, 0}},
                                             BoundaryState{v * duration, v, {0, 0}});
  for (const auto& target : targets) EXPECT_LT((s.value(target.t) - target.position).norm(), 1e-6);
}

TEST(Fit, CircularArcIsFittedWithinAMillimetre) {
  // Arc of radius 5 m at 0.6 m/s (omega = 0.12 rad/s) over 6 s, start state on the arc.
  const double r = 5.0;
  const double w = 0.6 / r;
  auto arc = [&](double t) {
    return Eigen::Vector2d(r * std::sin(w * t), r * (1 - std::cos(w * t)));
  };
  auto arcVel = [&](double t) {
    return Eigen::Vector2d(0.6 * std::cos(w * t), 0.6 * std::sin(w * t));
  };
  auto arcAcc = [&](double t) {
    return Eigen::Vector2d(-0.6 * w * std::sin(w * t), 0.6 * w * std::cos(w * t));
  };
  const double dt = 0.5;
  const int n = 15;  // 12 segments = 6 s
  const double duration = (n - 3) * dt;
  std::vector<FitTarget> targets;
  for (double t = 0.0; t <= duration + 1e-9; t += 0.05) targets.push_back({t, arc(t)});
  const UniformBSpline s =
      fitUniformBSpline(targets, n, 3, dt, {arc(0), arcVel(0), arcAcc(0)},
                        BoundaryState{arc(duration), arcVel(duration), arcAcc(duration)});
  double worst = 0.0;
  for (const auto& target : targets)
    worst = std::max(worst, (s.value(target.t) - target.position).norm());
  EXPECT_LT(worst, 1e-3);
}

TEST(Fit, ReusedSystemsServeNewDataAndOtherTimesGetTheirOwn) {
  // Three straight lines at different speeds, each sampled at its own times, fitted in turn
  // twice over and then with the first times but a new line: more distinct time sets than a
  // thread keeps factorised, and data changing under equal times. Each fit must reproduce its
  // own line (a stale system or right-hand side would not).
  const double dt = 0.5;
  const int n = 20;
  const double duration = (n - 3) * dt;
  auto fitLine = [&](const Eigen::Vector2d& v, double step) {
    std::vector<FitTarget> targets;
    for (double t = 0.0; t <= duration + 1e-9; t += step) targets.push_back({t, v * t});
    const UniformBSpline s = fitUniformBSpline(targets, n, 3, dt, {{0, 0}, v, {0, 0}},
                                               BoundaryState{v * duration, v, {0, 0}});
    double worst = 0.0;
    for (const auto& target : targets)
      worst = std::max(worst, (s.value(target.t) - target.position).norm());
    return worst;
  };
  const Eigen::Vector2d lines[3] = {{0.6, 0.0}, {0.3, 0.4}, {-0.2, 0.5}};
  const double steps[3] = {0.1, 0.125, 0.2};
  for (int round = 0; round < 2; ++round) {
    for (int k = 0; k < 3; ++k) EXPECT_LT(fitLine(lines[k], steps[k]), 1e-6) << round << k;
  }
  EXPECT_LT(fitLine({0.1, -0.7}, steps[0]), 1e-6);
  EXPECT_LT(fitLine({0.1, -0.7}, steps[0]), 1e-6);
}

TEST(Fit, RejectsTargetsOutsideTheDuration) {
  std::vector<FitTarget> targets{{100.0, {0, 0}}};
  EXPECT_THROW(fitUniformBSpline(targets, 10, 3, 0.5, {}, std::nullopt), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::planner

namespace orchard_nav::planner {
namespace {

TEST(BrakeToStopAt, BrakesToRestAtTheStopDistanceWithinTheDeceleration) {
  // Straight samples every 0.1 m at 0.6 m/s; stop at 0.95 m with a = 0.5 m/s^2. By hand: the
  // braking curve sqrt(2 a (0.95 - s)) falls below 0.6 m/s for s > 0.95 - 0.36 = 0.59 m.
  std::vector<TrajectorySample> samples;
  for (int k = 0; k <= 30; ++k) samples.push_back({0.1 * k, 0.0, 0.0, k * 0.1 / 0.6, 0.6});
  const auto out = brakeToStopAt(samples, 0.95, 0.5);
  ASSERT_GE(out.size(), 2u);
  EXPECT_NEAR(out.back().x, 0.95, 1e-9);
  EXPECT_EQ(out.back().v, 0.0);
  EXPECT_NEAR(out.front().v, 0.6, 1e-12);
  for (std::size_t k = 1; k < out.size(); ++k) {
    EXPECT_GT(out[k].t, out[k - 1].t);
    EXPECT_LE(out[k].v, out[k - 1].v + 1e-12);
    const double s = out[k].x;
    EXPECT_NEAR(out[k].v, std::min(0.6, std::sqrt(2 * 0.5 * std::max(0.0, 0.95 - s))), 1e-9);
  }
  // Unchanged timing before the braking starts (0.5 m at 0.6 m/s).
  EXPECT_NEAR(out[5].t, 0.5 / 0.6, 1e-9);
  EXPECT_THROW(brakeToStopAt({}, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(brakeToStopAt(samples, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::planner
