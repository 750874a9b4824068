// World generation (layout, ground bound, determinism) and the grid-accelerated ray cast
// against a brute-force cast over every object.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "orchard_nav/sim/world.hpp"
#include "sim_test_worlds.hpp"

namespace orchard_nav::sim {
namespace {

WorldDescription exactRows() {
  WorldDescription d;
  d.rows.count = 3;
  d.rows.length = 6.0;  // plants at 0, 1.5, 3, 4.5, 6 → 5 per row
  d.rows.start_x = 1.0;
  d.rows.first_row_y = -4.5;
  d.trees.position_jitter = 0.0;
  d.trees.trunk_radius_jitter = 0.0;
  d.trees.trunk_height_jitter = 0.0;
  d.trees.canopy_radius_jitter = 0.0;
  d.trees.canopy_half_height_jitter = 0.0;
  d.ground.amplitude = 0.0;
  d.ground.slope_x = 0.0;
  return d;
}

TEST(World, RowsAndTreesFollowTheDescription) {
  const World world(exactRows(), 3);
  ASSERT_EQ(world.trees().size(), 15u);
  for (const Tree& t : world.trees()) {
    EXPECT_DOUBLE_EQ(t.trunk.cx, 1.0 + 1.5 * t.plant);
    EXPECT_DOUBLE_EQ(t.trunk.cy, -4.5 + 4.5 * t.row);
    EXPECT_DOUBLE_EQ(t.trunk.radius, 0.06);
    ASSERT_TRUE(t.canopy);
    // Canopy bottom at trunk_height = 0.7 above the flat ground: centre z = 0.7 + 0.9.
    EXPECT_DOUBLE_EQ(t.canopy->center.z(), 1.6);
    EXPECT_DOUBLE_EQ(t.canopy->radii.x(), 0.7);
    EXPECT_LT(t.trunk.z_min, 0.0);  // buried, never floating
  }
}

TEST(World, MissingPlantsAndNoCanopy) {
  WorldDescription d = exactRows();
  d.rows.missing_probability = 1.0;
  EXPECT_TRUE(World(d, 1).trees().empty());
  d.rows.missing_probability = 0.0;
  d.trees.canopy = false;
  const World bare(d, 1);
  for (const Tree& t : bare.trees()) {
    EXPECT_FALSE(t.canopy);
    EXPECT_DOUBLE_EQ(t.trunk.z_max, 0.7);
  }
}

TEST(World, GroundStaysWithinItsAmplitudeOfThePlane) {
  WorldDescription d;
  d.ground.amplitude = 0.04;
  d.ground.slope_x = 0.01;
  const World world(d, 5);
  double lo = 1e9;
  double hi = -1e9;
  for (double x = -20.0; x <= 20.0; x += 0.37) {
    for (double y = -10.0; y <= 10.0; y += 0.41) {
      const double deviation = world.ground().height(x, y) - 0.01 * x;
      EXPECT_LE(std::abs(deviation), 0.04 + 1e-12);
      lo = std::min(lo, deviation);
      hi = std::max(hi, deviation);
    }
  }
  EXPECT_GT(hi - lo, 0.02);  // it is not flat
}

TEST(World, DeterministicForASeedAndDifferentAcrossSeeds) {
  const WorldDescription d = testing::orchardDescription();
  const World a(d, 11);
  const World b(d, 11);
  const World c(d, 12);
  ASSERT_EQ(a.trees().size(), b.trees().size());
  bool any_difference = false;
  for (std::size_t i = 0; i < a.trees().size(); ++i) {
    EXPECT_EQ(a.trees()[i].trunk.cx, b.trees()[i].trunk.cx);
    EXPECT_EQ(a.trees()[i].canopy->radii, b.trees()[i].canopy->radii);
    any_difference |= a.trees()[i].trunk.cx != c.trees()[i].trunk.cx;
  }
  EXPECT_TRUE(any_difference);
  EXPECT_EQ(a.ground().height(3.0, 1.0), b.ground().height(3.0, 1.0));
  EXPECT_NE(a.ground().height(3.0, 1.0), c.ground().height(3.0, 1.0));
}

TEST(World, ObstaclesStandOnTheGround) {
  WorldDescription d;
  d.ground.slope_x = 0.1;
  d.ground.amplitude = 0.0;
  BoxObstacleDescription box;
  box.x = 5.0;
  box.height = 1.0;
  d.boxes.push_back(box);
  CylinderObstacleDescription cyl;
  cyl.name = "post";
  cyl.x = 10.0;
  d.cylinders.push_back(cyl);
  const World world(d, 1);
  // Ground at x = 5 is 0.5: the box spans [0.45, 1.5].
  EXPECT_NEAR(world.boxes()[0].shape.z_min, 0.45, 1e-12);
  EXPECT_NEAR(world.boxes()[0].shape.z_max, 1.5, 1e-12);
  EXPECT_EQ(world.boxes()[0].name, "box_0");
  EXPECT_EQ(world.describe({ObjectKind::kCylinder, 0}), "cylinder 'post'");
}

TEST(World, InvalidDescriptionNamesTheField) {
  WorldDescription d;
  d.rows.spacing = -1.0;
  try {
    World(d, 1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rows.spacing"), std::string::npos) << e.what();
  }
  d = WorldDescription{};
  d.boxes.push_back(BoxObstacleDescription{});
  d.boxes[0].width = 0.0;
  try {
    World(d, 1);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("boxes[0].width"), std::string::npos) << e.what();
  }
}

// Nearest hit over the ground and every object, without the grid.
std::optional<double> bruteForce(const World& w, const Ray& ray, double t_max) {
  std::optional<double> best;
  const auto keep = [&](const std::optional<SurfaceHit>& h) {
    if (h && (!best || h->t < *best)) {
      best = h->t;
    }
  };
  keep(w.ground().intersect(ray, 0.0, t_max));
  for (const Tree& t : w.trees()) {
    keep(intersect(ray, t.trunk, 0.0, t_max));
    if (t.canopy) {
      keep(intersect(ray, *t.canopy, 0.0, t_max));
    }
  }
  for (const NamedBox& b : w.boxes()) {
    keep(intersect(ray, b.shape, 0.0, t_max));
  }
  for (const NamedCylinder& c : w.cylinders()) {
    keep(intersect(ray, c.shape, 0.0, t_max));
  }
  return best;
}

TEST(World, GridCastAgreesWithBruteForce) {
  const World world(testing::orchardDescription(), 4);
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> x(-8.0, 60.0);
  std::uniform_real_distribution<double> y(-8.0, 8.0);
  std::uniform_real_distribution<double> z(0.2, 3.0);
  std::normal_distribution<double> dir(0.0, 1.0);
  int hits = 0;
  for (int k = 0; k < 20000; ++k) {
    Eigen::Vector3d d(dir(rng), dir(rng), 0.3 * dir(rng));
    const Ray ray{Eigen::Vector3d(x(rng), y(rng), z(rng)), d.normalized()};
    const auto fast = world.castRay(ray, 0.0, 80.0);
    const auto slow = bruteForce(world, ray, 80.0);
    ASSERT_EQ(fast.has_value(), slow.has_value()) << k;
    if (fast) {
      EXPECT_NEAR(fast->t, *slow, 1e-9) << k;
      ++hits;
    }
  }
  EXPECT_GT(hits, 10000);
}

TEST(World, FarApartObjectsAndBrokenRaysDoNotBreakTheCast) {
  // Objects 10 000 km apart force a coarse grid; the cast must stay exact.
  const World world = testing::sceneWith(
      {}, {VerticalCylinder{5.0, 0.0, 0.5, -1.0, 1.0}, VerticalCylinder{1e7, 0.0, 0.5, -1.0, 1.0}});
  const Ray ray{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  const auto hit = world.castRay(ray, 0.0, 100.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.5, 1e-9);
  const double nan = std::nan("");
  EXPECT_FALSE(world.castRay(Ray{Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::UnitX()}, 0, 100));
  EXPECT_FALSE(world.castRay(Ray{Eigen::Vector3d(1e300, 0, 0), -Eigen::Vector3d::UnitX()}, 0, 1));
  EXPECT_FALSE(world.castRay(ray, 5.0, 5.0));
}

}  // namespace
}  // namespace orchard_nav::sim
