// Footprint collision and signed clearance for hand-made placements.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/sim/collision.hpp"
#include "sim_test_worlds.hpp"

namespace orchard_nav::sim {
namespace {

// 2 m × 1 m rectangle at the origin: half extents a = 1, b = 0.5.
OrientedRectangle unitRect(double yaw = 0.0) { return {Eigen::Vector2d::Zero(), yaw, 1.0, 0.5}; }

TEST(SignedDistance, RectangleToCircle) {
  // Beside the short face: 3 − 1 − 0.5.
  EXPECT_NEAR(signedDistance(unitRect(), Circle{{3.0, 0.0}, 0.5}), 1.5, 1e-12);
  // Off the corner (1, 0.5): √((2−1)² + (1.5−0.5)²) − 0.5 = √2 − 0.5.
  EXPECT_NEAR(signedDistance(unitRect(), Circle{{2.0, 1.5}, 0.5}), std::sqrt(2.0) - 0.5, 1e-12);
  // Centre inside at (0.2, 0): nearest face is y = ±0.5 → −0.5, minus r = 0.1.
  EXPECT_NEAR(signedDistance(unitRect(), Circle{{0.2, 0.0}, 0.1}), -0.6, 1e-12);
  // Touching exactly: 1 + 0.5 = 1.5.
  EXPECT_NEAR(signedDistance(unitRect(), Circle{{1.5, 0.0}, 0.5}), 0.0, 1e-12);
  // Turned 90°: the long axis is along y, so the circle at (0, 3) is 3 − 1 − 0.5 away.
  EXPECT_NEAR(signedDistance(unitRect(M_PI / 2), Circle{{0.0, 3.0}, 0.5}), 1.5, 1e-12);
}

TEST(SignedDistance, RectangleToRectangle) {
  const OrientedRectangle square_at_3{{3.0, 0.0}, 0.0, 0.5, 0.5};
  EXPECT_NEAR(signedDistance(unitRect(), square_at_3), 3.0 - 1.0 - 0.5, 1e-12);
  // Turned 45°, its corner points at −x from 3 − 0.5·√2.
  const OrientedRectangle diamond{{3.0, 0.0}, M_PI / 4, 0.5, 0.5};
  EXPECT_NEAR(signedDistance(unitRect(), diamond), 3.0 - 0.5 * std::sqrt(2.0) - 1.0, 1e-12);
  // Diagonal gap between corners (1, 0.5) and (2, 1.5): √2.
  const OrientedRectangle diagonal{{2.5, 2.0}, 0.0, 0.5, 0.5};
  EXPECT_NEAR(signedDistance(unitRect(), diagonal), std::sqrt(2.0), 1e-12);
  // Overlap: x intervals [−1, 1] and [0.5, 2.5] overlap by 0.5 (y by 1): −0.5.
  const OrientedRectangle overlapping{{1.5, 0.0}, 0.0, 1.0, 0.5};
  EXPECT_NEAR(signedDistance(unitRect(), overlapping), -0.5, 1e-12);
  // Symmetric.
  EXPECT_NEAR(signedDistance(diamond, unitRect()), signedDistance(unitRect(), diamond), 1e-12);
}

TEST(Collision, FootprintAgainstTrunkBoxAndCylinder) {
  // Vehicle 1.2 × 0.8 (half 0.6 × 0.4). A trunk r = 0.1 at (2, 0); a box 1 × 1 centred at
  // (0, 3); a cylinder r = 0.3 at (−3, 0). Clearances at the origin: trunk 2 − 0.6 − 0.1 =
  // 1.3; box 3 − 0.5 − 0.4 = 2.1; cylinder 3 − 0.6 − 0.3 = 2.1. Nearest: the trunk.
  Tree tree;
  tree.trunk = VerticalCylinder{2.0, 0.0, 0.1, 0.0, 1.0};
  // A canopy hanging over the vehicle never counts (it is above it).
  tree.canopy = Ellipsoid{Eigen::Vector3d(0.0, 0.0, 2.0), Eigen::Vector3d(1.5, 1.5, 1.0)};
  const World world(testing::farGround(), {tree},
                    {NamedBox{"crate", OrientedBox{0.0, 3.0, 0.0, 0.5, 0.5, 0.0, 1.0}}},
                    {NamedCylinder{"post", VerticalCylinder{-3.0, 0.0, 0.3, 0.0, 1.0}}});
  TrackedVehicleParameters vehicle;
  vehicle.length = 1.2;
  vehicle.width = 0.8;

  const Clearance at_origin = minimumClearance(world, footprintAt(Pose2D{}, vehicle));
  EXPECT_NEAR(at_origin.distance, 1.3, 1e-12);
  EXPECT_EQ(at_origin.nearest, (ObjectRef{ObjectKind::kTrunk, 0}));
  EXPECT_FALSE(checkCollision(world, footprintAt(Pose2D{}, vehicle)).colliding);

  // 1.35 m ahead the front face (x = 1.95) is 0.05 m into the trunk (its near side at 1.9).
  const OrientedRectangle ahead = footprintAt(Pose2D{1.35, 0.0, 0.0}, vehicle);
  const CollisionReport hit = checkCollision(world, ahead);
  ASSERT_TRUE(hit.colliding);
  ASSERT_EQ(hit.objects.size(), 1u);
  EXPECT_EQ(hit.objects[0], (ObjectRef{ObjectKind::kTrunk, 0}));
  EXPECT_NEAR(minimumClearance(world, ahead).distance, -0.05, 1e-12);
  EXPECT_EQ(world.describe(hit.objects[0]), "trunk 0 (row 0, plant 0)");

  // Turned 90° at (0, 1.8): the long half (0.6) now points at the box, 3 − 0.5 − 1.8 − 0.6
  // = 0.1 away.
  const Clearance turned =
      minimumClearance(world, footprintAt(Pose2D{0.0, 1.8, M_PI / 2}, vehicle));
  EXPECT_NEAR(turned.distance, 0.1, 1e-12);
  EXPECT_EQ(turned.nearest, (ObjectRef{ObjectKind::kBox, 0}));

  // The footprint offset moves the rectangle ahead of base_link: 0.2 m closer to the trunk.
  vehicle.footprint_offset_x = 0.2;
  EXPECT_NEAR(minimumClearance(world, footprintAt(Pose2D{}, vehicle)).distance, 1.1, 1e-12);
}

TEST(Collision, EmptyWorldHasInfiniteClearance) {
  const World world = testing::sceneWith({}, {});
  const Clearance c = minimumClearance(world, unitRect());
  EXPECT_TRUE(std::isinf(c.distance));
  EXPECT_EQ(c.nearest.kind, ObjectKind::kNone);
}

}  // namespace
}  // namespace orchard_nav::sim
