// Cost terms: hand-computed values and analytic gradients against central finite differences.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "orchard_nav/planner/cost_terms.hpp"

namespace orchard_nav::planner {
namespace {

using Term = std::function<double(const Eigen::Matrix2Xd&, Eigen::Matrix2Xd*)>;

/// ||g_analytic - g_fd|| / max(||g_fd||, 1e-8), central differences with step h.
double gradientRelativeError(const Term& term, const Eigen::Matrix2Xd& q, double h = 1e-6) {
  Eigen::Matrix2Xd g = Eigen::Matrix2Xd::Zero(2, q.cols());
  term(q, &g);
  Eigen::Matrix2Xd fd(2, q.cols());
  for (int i = 0; i < q.cols(); ++i) {
    for (int d = 0; d < 2; ++d) {
      Eigen::Matrix2Xd qp = q, qm = q;
      qp(d, i) += h;
      qm(d, i) -= h;
      fd(d, i) = (term(qp, nullptr) - term(qm, nullptr)) / (2 * h);
    }
  }
  return (g - fd).norm() / std::max(fd.norm(), 1e-8);
}

/// A wiggly random trajectory whose speeds, accelerations and turns exceed moderate limits.
Eigen::Matrix2Xd randomControlPoints(unsigned seed, int n = 14) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  Eigen::Matrix2Xd q(2, n);
  for (int i = 0; i < n; ++i) q.col(i) = Eigen::Vector2d(0.35 * i + u(rng), u(rng));
  return q;
}

TEST(FeasibilityPenalty, MatchesEquation9ByHand) {
  Eigen::Vector2d g;
  // ||x|| = 5 > 3: (25 - 9)^2 = 256, gradient 4 (25 - 9) x = 64 x.
  EXPECT_DOUBLE_EQ(feasibilityPenalty({3.0, 4.0}, 3.0, &g), 256.0);
  EXPECT_DOUBLE_EQ(g.x(), 192.0);
  EXPECT_DOUBLE_EQ(g.y(), 256.0);
  EXPECT_DOUBLE_EQ(feasibilityPenalty({3.0, 4.0}, 5.0, &g), 0.0);
  EXPECT_DOUBLE_EQ(g.norm(), 0.0);
}

TEST(SmoothnessCost, MatchesEquation6ByHand) {
  // Q = (0,0), (1,0), (3,0), dt = 0.5: A_0 = (3 - 2 + 0) / 0.25 = 4 -> J_s = 16.
  Eigen::Matrix2Xd q(2, 3);
  q << 0, 1, 3, 0, 0, 0;
  EXPECT_DOUBLE_EQ(SmoothnessCost(0.5).evaluate(q, nullptr), 16.0);
}

TEST(CollisionCost, IsTheCubeOfTheAnchorDistance) {
  Eigen::Matrix2Xd q = Eigen::Matrix2Xd::Zero(2, 4);
  q.col(2) = Eigen::Vector2d(1.0, 1.0);
  // d = ||(1,1) - (4,5)|| = 5 -> 125; gradient 3 d (Q - p) = 15 (-3, -4).
  const CollisionCost c({{2, {4.0, 5.0}}});
  Eigen::Matrix2Xd g = Eigen::Matrix2Xd::Zero(2, 4);
  EXPECT_DOUBLE_EQ(c.evaluate(q, &g), 125.0);
  EXPECT_DOUBLE_EQ(g(0, 2), -45.0);
  EXPECT_DOUBLE_EQ(g(1, 2), -60.0);
  EXPECT_THROW(CollisionCost({{7, {0, 0}}}).evaluate(q, nullptr), std::invalid_argument);
}

TEST(CurvatureCost, MengerCurvatureOfPointsOnACircle) {
  // Three points on a circle of radius 2 have curvature 1/2.
  const double r = 2.0;
  const Eigen::Vector2d a(r, 0), b(r * std::cos(0.7), r * std::sin(0.7)),
      c(r * std::cos(1.9), r * std::sin(1.9));
  EXPECT_NEAR(CurvatureCost::mengerCurvature(a, b, c), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(CurvatureCost::mengerCurvature(a, a, c), 0.0);
}

TEST(CostGradients, SmoothnessMatchesFiniteDifferences) {
  const SmoothnessCost term(0.5);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    EXPECT_LT(gradientRelativeError([&](auto& q, auto* g) { return term.evaluate(q, g); },
                                    randomControlPoints(seed)),
              1e-5);
  }
}

TEST(CostGradients, CollisionMatchesFiniteDifferences) {
  const CollisionCost term({{3, {1.0, 1.2}}, {4, {1.4, 1.3}}, {5, {1.8, -0.9}}});
  for (unsigned seed = 1; seed <= 5; ++seed) {
    EXPECT_LT(gradientRelativeError([&](auto& q, auto* g) { return term.evaluate(q, g); },
                                    randomControlPoints(seed)),
              1e-5);
  }
}

TEST(CostGradients, FeasibilityMatchesFiniteDifferencesWithActiveLimits) {
  // Limits low enough that most V_i and A_i violate them (both branches of g are exercised).
  const FeasibilityCost term(0.5, 0.7, 0.8, 2.0, 3.0);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::Matrix2Xd q = randomControlPoints(seed);
    ASSERT_GT(term.evaluate(q, nullptr), 0.0);
    EXPECT_LT(gradientRelativeError([&](auto& qq, auto* g) { return term.evaluate(qq, g); }, q),
              1e-5);
  }
}

TEST(CostGradients, CurvatureMatchesFiniteDifferencesWithActiveLimit) {
  const CurvatureCost term(0.5);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::Matrix2Xd q = randomControlPoints(seed);
    ASSERT_GT(term.evaluate(q, nullptr), 0.0);
    EXPECT_LT(gradientRelativeError([&](auto& qq, auto* g) { return term.evaluate(qq, g); }, q),
              1e-5);
  }
}

TEST(CostGradients, PathAttractionMatchesFiniteDifferences) {
  std::vector<bool> attracted(14, true);
  attracted[4] = false;  // an anchored index is not attracted
  const PathAttractionCost term(randomControlPoints(99), attracted);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    EXPECT_LT(gradientRelativeError([&](auto& q, auto* g) { return term.evaluate(q, g); },
                                    randomControlPoints(seed)),
              1e-5);
  }
}

/// Obstacle points every 0.5 m along both sides of the random trajectories' corridor (control
/// points in |y| <= 0.4), 0.7 m from its centre line: the penalty at d_c = 0.8 m is active.
ObstacleIndex clearanceTestObstacles() {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k <= 10; ++k) points.emplace_back(0.5 * k, k % 2 == 0 ? 0.7 : -0.7);
  ObstacleIndex obstacles;
  obstacles.build(std::move(points));
  return obstacles;
}

TEST(CostGradients, ClearanceMatchesFiniteDifferences) {
  const ObstacleIndex obstacles = clearanceTestObstacles();
  const ClearanceCost term(obstacles, 3, 0.8, 4);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::Matrix2Xd q = randomControlPoints(seed);
    ASSERT_GT(term.evaluate(q, nullptr), 0.0) << "seed " << seed << ": no active penalty";
    EXPECT_LT(gradientRelativeError([&](auto& qq, auto* g) { return term.evaluate(qq, g); }, q),
              1e-5);
  }
}

TEST(ClearanceCost, IsTheCubedLackOfClearanceAveragedPerSegment) {
  // All control points at (0, 0): the curve is that point; one obstacle 0.5 m away, d_c = 0.8.
  // Each of the N - p = 2 segments contributes S samples of (0.8 - 0.5)^3 / S = 0.027.
  ObstacleIndex obstacles;
  obstacles.build({{0.0, 0.5}});
  const ClearanceCost term(obstacles, 3, 0.8, 5);
  const Eigen::Matrix2Xd q = Eigen::Matrix2Xd::Zero(2, 5);
  Eigen::Matrix2Xd grad = Eigen::Matrix2Xd::Zero(2, 5);
  EXPECT_NEAR(term.evaluate(q, &grad), 2 * 0.027, 1e-12);
  // Pushed away from the obstacle (-y): the gradient of J points towards it, +y, on every point.
  for (int i = 0; i < 5; ++i) EXPECT_GT(grad(1, i), 0.0) << "control point " << i;
  EXPECT_NEAR(grad.row(0).norm(), 0.0, 1e-12);
}

TEST(ClearanceCost, IsZeroBeyondTheClearanceAndWithoutObstacles) {
  ObstacleIndex obstacles;
  obstacles.build({{0.0, 0.81}});
  const Eigen::Matrix2Xd q = Eigen::Matrix2Xd::Zero(2, 5);
  EXPECT_EQ(ClearanceCost(obstacles, 3, 0.8).evaluate(q, nullptr), 0.0);
  const ObstacleIndex none;
  EXPECT_EQ(ClearanceCost(none, 3, 0.8).evaluate(q, nullptr), 0.0);
  EXPECT_THROW(ClearanceCost(none, 3, 0.0), std::invalid_argument);
  EXPECT_THROW(ClearanceCost(none, 0, 0.8), std::invalid_argument);
}

TEST(PathAttractionCost, IsTheSquaredDistanceOfAttractedPoints) {
  Eigen::Matrix2Xd ref = Eigen::Matrix2Xd::Zero(2, 3);
  Eigen::Matrix2Xd q(2, 3);
  q << 3, 1, 0, 4, 1, 2;  // columns (3,4), (1,1), (0,2)
  // Attracted 0 and 2: 25 + 4 = 29; column 1 is ignored.
  EXPECT_DOUBLE_EQ(PathAttractionCost(ref, {true, false, true}).evaluate(q, nullptr), 29.0);
}

TEST(CostGradients, WeightedTotalMatchesFiniteDifferences) {
  const TrajectoryCost total(
      SmoothnessCost(0.5), CollisionCost({{4, {1.0, 1.0}}}),
      FeasibilityCost(0.5, 0.7, 0.8, 2.0, 3.0), CurvatureCost(0.5),
      CostWeights{1.5, 100.0, 0.7, 0.2, 0.4},
      PathAttractionCost(randomControlPoints(42), std::vector<bool>(14, true)));
  for (unsigned seed = 1; seed <= 5; ++seed) {
    EXPECT_LT(gradientRelativeError([&](auto& q, auto* g) { return total.evaluate(q, g); },
                                    randomControlPoints(seed)),
              1e-5);
  }
}

TEST(TrajectoryCost, IsTheWeightedSumOfTheTerms) {
  const Eigen::Matrix2Xd q = randomControlPoints(9);
  const SmoothnessCost s(0.5);
  const CollisionCost c({{4, {1.0, 1.0}}});
  const FeasibilityCost k(0.5, 0.7, 0.8, 2.0, 3.0);
  const TrajectoryCost total(s, c, k, CurvatureCost(0.5), CostWeights{1.5, 100.0, 0.7, 0.0});
  EXPECT_NEAR(
      total.evaluate(q, nullptr),
      1.5 * s.evaluate(q, nullptr) + 100.0 * c.evaluate(q, nullptr) + 0.7 * k.evaluate(q, nullptr),
      1e-9);
}

}  // namespace
}  // namespace orchard_nav::planner
