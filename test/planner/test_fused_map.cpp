// The fused obstacle map (FusedObstacleMap) alone and as the planner's obstacles: memory of what
// is out of view, clearing of what is seen through (after the documented number of clouds),
// heights, clamping, the window, and plans that keep clear of mapped but unseen obstacles.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/planner/fused_obstacle_map.hpp"
#include "orchard_nav/planner/local_planner.hpp"
#include "scenes.hpp"

namespace orchard_nav::planner {
namespace {

using Cloud = std::vector<Eigen::Vector3f>;

/// A wall across x = `x` from y = -half to +half, points every 0.02 m at heights `z`.
void appendWall(Cloud& cloud, double x, double half, std::initializer_list<double> z) {
  for (double y = -half; y <= half + 1e-9; y += 0.02) {
    for (double h : z) {
      cloud.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(h));
    }
  }
}

/// Number of the map's points within `radius` of `centre`.
int pointsNear(const FusedObstacleMap& map, const Eigen::Vector2d& centre, double radius) {
  int n = 0;
  for (const auto& p : map.occupiedPoints()) n += (p - centre).norm() < radius ? 1 : 0;
  return n;
}

const Eigen::Vector3d kSensor(0.0, 0.0, 0.5);

TEST(FusedObstacleMap, ObstacleOutOfViewStaysMapped) {
  FusedObstacleMap map{FusedMapSettings{}};
  Cloud first;
  scenes::appendCylinder(first, 4.0, 0.0, 0.25, 32);
  map.integrate(first, kSensor);
  ASSERT_GT(pointsNear(map, {4.0, 0.0}, 0.3), 0);
  // Ten clouds that see only a wall off to the side: no ray passes the obstacle.
  Cloud side;
  appendWall(side, 6.0, 0.5, {0.3, 0.5, 0.7});
  for (auto& p : side) p.y() += 4.0f;
  for (int k = 0; k < 10; ++k) map.integrate(side, kSensor);
  EXPECT_GT(map.occupancy({4.25, 0.0}), 0.5);
  EXPECT_GE(pointsNear(map, {4.0, 0.0}, 0.3), 32);  // its near side, one point per sub-cell
}

TEST(FusedObstacleMap, FalseReturnSeenOnceIsClearedAfterThreeCloudsSeeingThroughIt) {
  FusedObstacleMap map{FusedMapSettings{}};
  Cloud wall;
  appendWall(wall, 8.0, 1.0, {0.3, 0.5, 0.7});
  Cloud first = wall;
  first.emplace_back(3.05f, 0.05f, 0.5f);  // dust: one return, on the line of sight to the wall
  map.integrate(first, kSensor);
  ASSERT_GT(map.occupancy({3.05, 0.05}), 0.5);
  // Documented N = 3: log-odds 0.847 after the hit, -0.405 per cloud seeing through.
  map.integrate(wall, kSensor);
  EXPECT_GT(map.occupancy({3.05, 0.05}), 0.5);
  map.integrate(wall, kSensor);
  EXPECT_GT(map.occupancy({3.05, 0.05}), 0.5);
  map.integrate(wall, kSensor);
  EXPECT_EQ(pointsNear(map, {3.05, 0.05}, 0.2), 0);
  EXPECT_LT(map.occupancy({3.05, 0.05}), 0.5);
  // The wall itself stays (hit every time).
  EXPECT_GT(pointsNear(map, {8.0, 0.0}, 0.1), 0);
}

TEST(FusedObstacleMap, RaysAboveALowBoxDoNotClearIt) {
  FusedObstacleMap map{FusedMapSettings{}};
  Cloud first;
  for (double y = -0.2; y <= 0.2; y += 0.02) {  // a box face 0.1 .. 0.5 m high
    for (double z = 0.1; z <= 0.51; z += 0.1) {
      first.emplace_back(3.0f, static_cast<float>(y), static_cast<float>(z));
    }
  }
  const Eigen::Vector3d high_sensor(0.0, 0.0, 1.0);
  map.integrate(first, high_sensor);
  // A wall at x = 8 seen at 1.0 m: the rays pass the box at 1.0 m, 0.5 m above its top.
  Cloud high_wall;
  appendWall(high_wall, 8.0, 1.0, {1.0});
  for (int k = 0; k < 10; ++k) map.integrate(high_wall, high_sensor);
  EXPECT_GT(pointsNear(map, {3.0, 0.0}, 0.25), 0);
  // Rays at the box's height clear it (control: the test can fail): a low wall at x = 4 seen at
  // 0.2 m, whose rays pass the box at 1 - 0.8 x 3 / 4 = 0.4 m.
  Cloud low_wall;
  appendWall(low_wall, 4.0, 1.0, {0.2});
  for (int k = 0; k < 10; ++k) map.integrate(low_wall, high_sensor);
  EXPECT_EQ(pointsNear(map, {3.0, 0.0}, 0.25), 0);
}

TEST(FusedObstacleMap, MovingObstacleLeavesNoTrail) {
  FusedObstacleMap map{FusedMapSettings{}};
  Cloud wall;
  appendWall(wall, 8.0, 5.0, {0.2, 0.4, 0.6, 0.8});  // behind every position
  Eigen::Vector2d at(4.0, -1.5);
  for (int k = 0; k < 30; ++k) {  // 0.1 m per cloud across the line of sight
    at.y() = -1.5 + 0.1 * k;
    Cloud cloud = wall;
    scenes::appendCylinder(cloud, at.x(), at.y(), 0.1, 16);
    map.integrate(cloud, kSensor);
    // Behind it at most the 6 clouds of a clamped cell (plus the cells its radius covers).
    for (const auto& p : map.occupiedPoints()) {
      if (p.x() > 7.5) continue;
      EXPECT_LT(at.y() - p.y(), 0.1 * 6 + 0.25) << "cloud " << k << ", trail at y = " << p.y();
    }
  }
  // Gone: six clouds of the wall alone leave nothing but the wall.
  for (int k = 0; k < 6; ++k) map.integrate(wall, kSensor);
  for (const auto& p : map.occupiedPoints()) EXPECT_GT(p.x(), 7.5) << "left at y = " << p.y();
}

TEST(FusedObstacleMap, ClampingBoundsTheCloudsNeededToClearACell) {
  FusedObstacleMap map{FusedMapSettings{}};
  Cloud wall;
  appendWall(wall, 8.0, 1.0, {0.3, 0.5, 0.7});
  Cloud with_post = wall;
  for (double z = 0.3; z <= 0.71; z += 0.2) with_post.emplace_back(3.05f, 0.05f, z);
  for (int k = 0; k < 50; ++k) map.integrate(with_post, kSensor);
  EXPECT_NEAR(map.occupancy({3.05, 0.05}), 0.9, 1e-3);  // clamp_max
  for (int k = 0; k < 5; ++k) map.integrate(wall, kSensor);
  EXPECT_GT(map.occupancy({3.05, 0.05}), 0.5) << "cleared before 6 clouds";
  map.integrate(wall, kSensor);
  EXPECT_LT(map.occupancy({3.05, 0.05}), 0.5);
}

TEST(FusedObstacleMap, WindowFollowsTheSensorAndLargeCoordinatesWork) {
  FusedMapSettings settings;
  settings.window_radius = 12.0;
  FusedObstacleMap map{settings};
  const Eigen::Vector3d far_away(5000.0, -4000.0, 0.5);
  map.integrate({Eigen::Vector3f(5005.05f, -4000.05f, 0.5f)}, far_away);
  EXPECT_EQ(map.occupiedCells(), 1u);
  EXPECT_GT(map.occupancy({5005.05, -4000.05}), 0.5);
  map.integrate({}, far_away + Eigen::Vector3d(10.0, 0.0, 0.0));  // still within 12 m
  EXPECT_EQ(map.occupiedCells(), 1u);
  map.integrate({}, far_away + Eigen::Vector3d(20.0, 0.0, 0.0));  // 15 m behind: forgotten
  EXPECT_EQ(map.occupiedCells(), 0u);
  // Across a re-anchoring (the sensor 1 km from the key anchor): a cell survives, with its value.
  settings.window_radius = 1000.0;
  FusedObstacleMap wide{settings};
  wide.integrate({Eigen::Vector3f(900.05f, 0.05f, 0.5f)}, Eigen::Vector3d(0.0, 0.0, 0.5));
  const double before = wide.occupancy({900.05, 0.05});
  wide.integrate({}, Eigen::Vector3d(1001.0, 0.0, 0.5));
  EXPECT_GT(before, 0.5);
  EXPECT_FLOAT_EQ(wide.occupancy({900.05, 0.05}), before);
  ASSERT_EQ(wide.occupiedPoints().size(), 1u);
  EXPECT_NEAR(wide.occupiedPoints()[0].x(), 900.05, 1e-3);
}

TEST(FusedObstacleMap, SettingsAreValidated) {
  FusedMapSettings bad;
  bad.prob_miss = 0.6;
  EXPECT_THROW(FusedObstacleMap{bad}, std::invalid_argument);
  bad = FusedMapSettings{};
  bad.point_spacing = 0.5;  // coarser than the cell
  EXPECT_THROW(FusedObstacleMap{bad}, std::invalid_argument);
  FusedObstacleMap map{FusedMapSettings{}};
  EXPECT_THROW(map.integrate({}, Eigen::Vector3d(NAN, 0.0, 0.0)), std::invalid_argument);
}

/// Min distance of the planned curve to the points of `cloud` (brute force).
double minClearance(const UniformBSpline& curve, const Cloud& cloud) {
  double best = INFINITY;
  for (double t = 0.0; t <= curve.duration(); t += 0.005) {
    const Eigen::Vector2d p = curve.value(t);
    for (const auto& o : cloud) best = std::min(best, (o.head<2>().cast<double>() - p).norm());
  }
  return best;
}

PlanningRequest requestAt(double x, double time) {
  PlanningRequest r;
  r.pose = {x, 0.0, 0.0};
  r.speed = 0.6;
  r.time = time;
  r.path = scenes::straightPath(0.0, 30.0);
  return r;
}

TEST(LocalPlannerMap, PlanKeepsClearOfAMappedObstacleNoLongerInTheCloud) {
  const Parameters params;
  Cloud rows;
  scenes::appendTreeRows(rows, -3.0, 20.0);
  Cloud with_obstacle = rows;
  Cloud obstacle;
  scenes::appendCylinder(obstacle, 4.0, 0.0, 0.25, 32);
  with_obstacle.insert(with_obstacle.end(), obstacle.begin(), obstacle.end());
  const Pose2D pose{0.0, 0.0, 0.0};

  LocalPlanner planner{params};
  ASSERT_TRUE(planner.updateMap(with_obstacle, params.sensorOrigin(pose)));
  // The obstacle drops out of the cloud (e.g. below the beams): the rows alone, no ray through it.
  ASSERT_TRUE(planner.updateMap(rows, params.sensorOrigin(pose)));
  const PlanningResult r = planner.plan(requestAt(0.0, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_GE(minClearance(*r.trajectory, obstacle), params.safeDistance());

  // Control: a planner that only ever saw the second cloud drives through the obstacle.
  LocalPlanner forgetful{params};
  ASSERT_TRUE(forgetful.updateMap(rows, params.sensorOrigin(pose)));
  const PlanningResult straight = forgetful.plan(requestAt(0.0, 0.0));
  ASSERT_TRUE(straight.ok()) << straight.reason;
  EXPECT_LT(minClearance(*straight.trajectory, obstacle), params.safeDistance());
}

TEST(LocalPlannerMap, FalseReturnSeenThroughNoLongerBendsThePlan) {
  Parameters params;
  params.sensor_z = 0.5;
  Cloud wall;
  appendWall(wall, 9.0, 2.0, {0.3, 0.5, 0.7});
  Cloud with_dust = wall;
  for (double y = -0.1; y <= 0.1; y += 0.05) with_dust.emplace_back(4.0f, y, 0.5f);
  const Pose2D pose{0.0, 0.0, 0.0};
  LocalPlanner planner{params};
  planner.updateMap(with_dust, params.sensorOrigin(pose));
  PlanningRequest request = requestAt(0.0, 0.0);
  request.path = scenes::straightPath(0.0, 6.0);
  const PlanningResult bent = planner.plan(request);
  ASSERT_TRUE(bent.ok()) << bent.reason;
  EXPECT_GT(bent.stats.colliding_points, 0);
  for (int k = 0; k < 3; ++k) planner.updateMap(wall, params.sensorOrigin(pose));
  planner.resetHotStart();
  const PlanningResult r = planner.plan(request);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.stats.colliding_points, 0);
  for (const auto& s : r.samples) EXPECT_LT(std::abs(s.y), 0.02) << "at x = " << s.x;
}

TEST(LocalPlannerMap, RefusesAnOversizedCloudOrANonFiniteOrigin) {
  Parameters params;
  params.max_obstacle_points = 10;
  LocalPlanner planner{params};
  EXPECT_FALSE(planner.updateMap(Cloud(11, Eigen::Vector3f(1.0f, 0.0f, 0.5f)), {0.0, 0.0, 1.0}));
  EXPECT_FALSE(planner.updateMap(Cloud(1, Eigen::Vector3f(1.0f, 0.0f, 0.5f)), {NAN, 0.0, 1.0}));
  EXPECT_EQ(planner.map().occupiedCells(), 0u);
  EXPECT_TRUE(planner.updateMap(Cloud(1, Eigen::Vector3f(1.0f, 0.0f, 0.5f)), {0.0, 0.0, 1.0}));
  EXPECT_EQ(planner.map().occupiedCells(), 1u);
}

}  // namespace
}  // namespace orchard_nav::planner
