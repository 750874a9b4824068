// Ray–primitive and ray–ground intersections against ranges derived by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/sim/height_field.hpp"
#include "orchard_nav/sim/shapes.hpp"

namespace orchard_nav::sim {
namespace {

constexpr double kInf = 1e9;
constexpr double kTol = 1e-9;

Ray rayFrom(Eigen::Vector3d o, Eigen::Vector3d d) { return Ray{o, d.normalized()}; }

TEST(RayCylinder, HeadOnSideHit) {
  // Axis at x = 5, r = 0.5: the near side is at x = 4.5, normal −x.
  const VerticalCylinder c{5.0, 0.0, 0.5, 0.0, 2.0};
  const auto hit = intersect(rayFrom({0, 0, 1}, {1, 0, 0}), c, 0.0, kInf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.5, kTol);
  EXPECT_NEAR(hit->normal.x(), -1.0, kTol);
}

TEST(RayCylinder, OffAxisChord) {
  // Ray y = 0.3 through a circle r = 0.5 centred at x = 5: x = 5 − √(0.25 − 0.09) = 4.6.
  const VerticalCylinder c{5.0, 0.3, 0.5, 0.0, 2.0};
  const auto hit = intersect(rayFrom({0, 0, 1}, {1, 0, 0}), c, 0.0, kInf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.6, kTol);
}

TEST(RayCylinder, TopCapAndMissAbove) {
  const VerticalCylinder c{5.0, 0.0, 0.5, 0.0, 1.0};
  // Straight down from z = 3 onto the top cap at z = 1: t = 2, normal +z.
  const auto cap = intersect(rayFrom({5, 0.2, 3}, {0, 0, -1}), c, 0.0, kInf);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(cap->t, 2.0, kTol);
  EXPECT_NEAR(cap->normal.z(), 1.0, kTol);
  // Horizontal at z = 1.5 passes over the top.
  EXPECT_FALSE(intersect(rayFrom({0, 0, 1.5}, {1, 0, 0}), c, 0.0, kInf));
  // Beyond t_max: no hit.
  EXPECT_FALSE(intersect(rayFrom({0, 0, 0.5}, {1, 0, 0}), c, 0.0, 4.0));
}

TEST(RayBox, AxisAlignedFace) {
  // Centre x = 4, half length 1: face at x = 3.
  const OrientedBox b{4.0, 0.0, 0.0, 1.0, 2.0, 0.0, 2.0};
  const auto hit = intersect(rayFrom({0, 0, 1}, {1, 0, 0}), b, 0.0, kInf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 3.0, kTol);
  EXPECT_NEAR(hit->normal.x(), -1.0, kTol);
}

TEST(RayBox, RotatedCornerFirst) {
  // A unit half-extent square turned 45° about (5, 0): its corner points at −x, at
  // x = 5 − √2; the face hit there has normal (−1, ±1)/√2.
  const OrientedBox b{5.0, 0.0, M_PI / 4.0, 1.0, 1.0, 0.0, 2.0};
  const auto hit = intersect(rayFrom({0, 0.01, 1}, {1, 0, 0}), b, 0.0, kInf);
  ASSERT_TRUE(hit);
  // On the face through (5 − √2, 0) with normal (−1, 1)/√2 (y > 0 side): x = 5 − √2 + y.
  EXPECT_NEAR(hit->t, 5.0 - std::sqrt(2.0) + 0.01, 1e-9);
  EXPECT_NEAR(hit->normal.x(), -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(hit->normal.y(), std::sqrt(0.5), 1e-9);
}

TEST(RayBox, FromInsideExitsAndTopFace) {
  const OrientedBox b{0.0, 0.0, 0.3, 1.0, 0.5, 0.0, 2.0};
  // From the centre straight up: the top face is 1 m above.
  const auto up = intersect(rayFrom({0, 0, 1}, {0, 0, 1}), b, 0.0, kInf);
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->t, 1.0, kTol);
  EXPECT_NEAR(up->normal.z(), 1.0, kTol);
  // From outside, above the box, horizontally: miss.
  EXPECT_FALSE(intersect(rayFrom({-5, 0, 2.5}, {1, 0, 0}), b, 0.0, kInf));
}

TEST(RayEllipsoid, AlongEachAxis) {
  const Ellipsoid e{Eigen::Vector3d(10, 0, 1), Eigen::Vector3d(2, 1, 0.5)};
  // Along x at the centre height: 10 − rx = 8.
  const auto side = intersect(rayFrom({0, 0, 1}, {1, 0, 0}), e, 0.0, kInf);
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 8.0, kTol);
  EXPECT_NEAR(side->normal.x(), -1.0, kTol);
  // Down from z = 5 over the centre: top at 1 + 0.5, t = 3.5.
  const auto top = intersect(rayFrom({10, 0, 5}, {0, 0, -1}), e, 0.0, kInf);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 3.5, kTol);
  // Offset y = 0.6 along x: (x−10)²/4 = 1 − 0.36 → x = 10 − 2·0.8 = 8.4.
  const auto chord = intersect(rayFrom({0, 0.6, 1}, {1, 0, 0}), e, 0.0, kInf);
  ASSERT_TRUE(chord);
  EXPECT_NEAR(chord->t, 8.4, kTol);
  EXPECT_FALSE(intersect(rayFrom({0, 1.1, 1}, {1, 0, 0}), e, 0.0, kInf));
}

TEST(RayGround, FlatPlaneAtAnAngle) {
  // z = 0.2; from z = 1 heading 30° below horizontal: t = 0.8 / sin 30° = 1.6.
  const HeightField g(0.2, 0.0, 0.0, {});
  const auto hit =
      g.intersect(rayFrom({0, 0, 1}, {std::cos(M_PI / 6), 0, -std::sin(M_PI / 6)}), 0.0, kInf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 1.6, 1e-5);
  EXPECT_NEAR(hit->normal.z(), 1.0, 1e-12);
}

TEST(RayGround, SlopeMeetsHorizontalRay) {
  // h = 0.1·x meets z = 1 at x = 10; the normal is (−0.1, 0, 1)/√1.01.
  const HeightField g(0.0, 0.1, 0.0, {});
  const auto hit = g.intersect(rayFrom({0, 0, 1}, {1, 0, 0}), 0.0, kInf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 10.0, 1e-5);
  EXPECT_NEAR(hit->normal.x(), -0.1 / std::sqrt(1.01), 1e-9);
  // Going uphill backwards, away from the slope: never hits.
  EXPECT_FALSE(g.intersect(rayFrom({0, 0, 1}, {-1, 0, 0}), 0.0, kInf));
}

TEST(RayGround, GrazingRayFindsFirstCrest) {
  // h = 0.05·sin x; a horizontal ray at z = 0.04 from x = 0 first meets the surface where
  // sin x = 0.8, x = asin 0.8 = 0.927295…, before the crest at π/2.
  const HeightField g(0.0, 0.0, 0.0, {GroundWave{0.05, 1.0, 0.0, 0.0}});
  const auto hit = g.intersect(rayFrom({0, 0, 0.04}, {1, 0, 0}), 0.0, kInf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, std::asin(0.8), 2e-5);
  // At z = 0.06 the ray clears every crest.
  EXPECT_FALSE(g.intersect(rayFrom({0, 0, 0.06}, {1, 0, 0}), 0.0, 1000.0));
}

TEST(RayGround, VerticalRayOnWave) {
  // Straight down at x = π/2 onto h = 0.05: from z = 1, t = 0.95.
  const HeightField g(0.0, 0.0, 0.0, {GroundWave{0.05, 1.0, 0.0, 0.0}});
  const auto hit = g.intersect(rayFrom({M_PI / 2, 0, 1}, {0, 0, -1}), 0.0, kInf);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 0.95, 1e-5);
  EXPECT_NEAR(g.height(M_PI / 2, 3.0), 0.05, 1e-12);
  EXPECT_NEAR(g.undulationBound(), 0.05, 1e-12);
}

TEST(RayGround, StartingUnderGroundReportsNothing) {
  const HeightField g(0.5, 0.0, 0.0, {});
  EXPECT_FALSE(g.intersect(rayFrom({0, 0, 0}, {1, 0, -0.1}), 0.0, kInf));
}

}  // namespace
}  // namespace orchard_nav::sim
