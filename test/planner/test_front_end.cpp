// Front-end: OctoMap occupancy and its inflation, A*, anchors.
#include <gtest/gtest.h>

#include <cmath>

#include "orchard_nav/planner/front_end.hpp"
#include "orchard_nav/planner/grid_astar.hpp"
#include "orchard_nav/planner/inflated_occupancy.hpp"
#include "orchard_nav/planner/obstacle_index.hpp"
#include "scenes.hpp"

namespace orchard_nav::planner {
namespace {

std::vector<Eigen::Vector2d> planar(const std::vector<Eigen::Vector3f>& cloud) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : cloud) out.push_back(p.head<2>().cast<double>());
  return out;
}

TEST(ObstacleIndex, NearestDistanceMatchesBruteForce) {
  const auto pts = planar(scenes::rowWithObstacle(6.0).cloud);
  ObstacleIndex index;
  EXPECT_TRUE(std::isinf(index.nearestDistance({0, 0})));
  index.build(pts);
  for (double x = -1.0; x < 12.0; x += 0.37) {
    for (double y = -2.0; y < 2.0; y += 0.41) {
      double best = INFINITY;
      for (const auto& p : pts) best = std::min(best, (p - Eigen::Vector2d(x, y)).norm());
      EXPECT_NEAR(index.nearestDistance({x, y}), best, 1e-12);
    }
  }
}

TEST(InflatedOccupancy, CountsOccupiedCellsAndInflatesByExactDistance) {
  // Two points in one 0.1 m cell and one in another: two cells.
  const std::vector<Eigen::Vector2d> pts{{1.01, 1.01}, {1.07, 1.09}, {2.55, 1.05}};
  InflatedOccupancy occ;
  occ.build(pts, {0.0, 0.0}, {4.0, 3.0}, 0.1, 0.5);
  EXPECT_EQ(occ.occupiedCells(), 2u);
  // Voxel centre (1.05, 1.05): a cell centre 0.45 m away is blocked, 0.55 m away is free.
  EXPECT_TRUE(occ.blocked(occ.cellOf({1.05 + 0.45, 1.05})));
  EXPECT_FALSE(occ.blocked(occ.cellOf({1.05, 1.05 + 0.55})));
  EXPECT_FALSE(occ.blocked(occ.cellOf({0.25, 2.75})));
  // Outside the window counts as blocked.
  EXPECT_TRUE(occ.blocked(occ.cellOf({-1.0, 1.0})));
}

TEST(InflatedOccupancy, LargeOdometryCoordinatesWork) {
  // 5 km from the origin: more than OctoMap's +-3276.8 m key range at 0.1 m.
  const std::vector<Eigen::Vector2d> pts{{5000.05, -4000.05}};
  InflatedOccupancy occ;
  occ.build(pts, {4998.0, -4002.0}, {5002.0, -3998.0}, 0.1, 0.3);
  EXPECT_EQ(occ.occupiedCells(), 1u);
  EXPECT_TRUE(occ.blocked(occ.cellOf({5000.05, -4000.05})));
}

TEST(GridAStar, FindsAPathAroundAnObstacleKeepingTheInflatedClearance) {
  const auto scene = scenes::rowWithObstacle(6.0);
  const auto pts = planar(scene.cloud);
  InflatedOccupancy occ;
  const double inflation = 0.825;
  occ.build(pts, {0.0, -3.0}, {12.0, 3.0}, 0.1, inflation);
  GridAStar astar;
  const auto path = astar.search(occ, {3.0, 0.0}, {9.0, 0.0});
  ASSERT_TRUE(path.has_value());
  EXPECT_GT(astar.lastExpansions(), 0);
  EXPECT_EQ(path->front(), Eigen::Vector2d(3.0, 0.0));
  EXPECT_EQ(path->back(), Eigen::Vector2d(9.0, 0.0));
  // Every point along tau keeps at least inflation - cell diagonal from every obstacle point.
  ObstacleIndex index;
  index.build(pts);
  double min_clearance = INFINITY;
  for (std::size_t i = 0; i + 1 < path->size(); ++i) {
    for (double f = 0.0; f <= 1.0; f += 0.01) {
      min_clearance = std::min(
          min_clearance, index.nearestDistance((*path)[i] + f * ((*path)[i + 1] - (*path)[i])));
    }
  }
  EXPECT_GE(min_clearance, inflation - 0.1 * std::sqrt(2.0));
  // It passes beside the obstacle: lateral offset at least obstacle radius + clearance.
  double max_offset = 0.0;
  for (const auto& p : *path) max_offset = std::max(max_offset, std::abs(p.y()));
  EXPECT_GT(max_offset, scenes::kObstacleRadius + 0.7);
}

TEST(GridAStar, TwoTierModeGoesThroughAGapNarrowerThanTheInflationInItsMiddle) {
  // Two walls of points along x at y = 0 and y = 1.6 from x = 2 to 4: the gap's centre line
  // y = 0.8 is 0.8 m from both. Inflated by 0.9 m the gap is closed; with the hard bound 0.7 m
  // it is open (cells with clearance >= 0.7: y in [0.7, 0.9]) and taken through its middle.
  std::vector<Eigen::Vector2d> pts;
  for (double x = 2.0; x <= 4.0 + 1e-9; x += 0.05) {
    pts.emplace_back(x, 0.0);
    pts.emplace_back(x, 1.6);
  }
  for (double y = -3.0; y <= 0.0 + 1e-9; y += 0.05) pts.emplace_back(3.0, y);  // close below
  for (double y = 1.6; y <= 5.0 + 1e-9; y += 0.05) pts.emplace_back(3.0, y);   // close above
  InflatedOccupancy occ;
  occ.build(pts, {0.0, -3.0}, {6.0, 5.0}, 0.1, 0.9);
  GridAStar astar;
  EXPECT_FALSE(astar.search(occ, {0.5, 0.8}, {5.5, 0.8}).has_value());
  const auto path = astar.search(occ, {0.5, 0.8}, {5.5, 0.8}, 0, 0.7);
  ASSERT_TRUE(path.has_value());
  ObstacleIndex index;
  index.build(pts);
  for (std::size_t i = 0; i + 1 < path->size(); ++i) {
    for (double f = 0.0; f <= 1.0; f += 0.01) {
      const Eigen::Vector2d q = (*path)[i] + f * ((*path)[i + 1] - (*path)[i]);
      // Inside the gap (x in [2, 4]) the path keeps the hard bound minus half a cell diagonal.
      if (q.x() >= 2.0 && q.x() <= 4.0) {
        EXPECT_GE(index.nearestDistance(q), 0.7 - 0.1 * std::sqrt(2.0) / 2.0) << q.transpose();
      }
    }
  }
}

TEST(GridAStar, TwoTierModeEscapesFromAStartInsideTheMargin) {
  // One point at the origin, inflated by 0.9 m; the start is 0.75 m from it (inside the
  // inflation, outside the hard bound 0.7 m), every neighbour of its cell blocked in the
  // one-tier mode. Two-tier mode finds the way out.
  const std::vector<Eigen::Vector2d> pts{{0.0, 0.0}};
  InflatedOccupancy occ;
  occ.build(pts, {-3.0, -3.0}, {3.0, 3.0}, 0.1, 0.9);
  GridAStar astar;
  // Start cell centre (0.05, 0.75): its neighbours' centres are at most 0.85 m from the point.
  EXPECT_FALSE(astar.search(occ, {0.0, 0.75}, {0.0, 2.5}).has_value());
  const auto path = astar.search(occ, {0.0, 0.75}, {0.0, 2.5}, 0, 0.7);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->back(), Eigen::Vector2d(0.0, 2.5));
}

TEST(GridAStar, ReportsNoPathWhenTheRowIsBlocked) {
  const auto pts = planar(scenes::blockedRow(6.0).cloud);
  InflatedOccupancy occ;
  occ.build(pts, {0.0, -3.0}, {12.0, 3.0}, 0.1, 0.825);
  GridAStar astar;
  EXPECT_FALSE(astar.search(occ, {3.0, 0.0}, {9.0, 0.0}).has_value());
}

TEST(FrontEnd, AnchorsEveryCollidingControlPointOnceInOrderOnTau) {
  const auto scene = scenes::rowWithObstacle(6.0);
  const auto pts = planar(scene.cloud);
  ObstacleIndex index;
  index.build(pts);
  // Straight control polygon along y = 0 every 0.3 m from x = 0 to 12.
  Eigen::Matrix2Xd q(2, 41);
  for (int i = 0; i < 41; ++i) q.col(i) = Eigen::Vector2d(0.3 * i, 0.0);
  const double d_safe = 0.725;
  FrontEnd fe(d_safe, 0.1, 0.1);
  fe.setObstacles(&index.points(), {-3.0, -3.0}, {15.0, 3.0});
  fe.beginCycle();
  const FrontEndResult r = fe.run(q, 3, 3, index, {});
  ASSERT_TRUE(r.feasible) << r.reason;
  // Colliding: |x - 6| < 0.25 + 0.725 -> x in (5.025, 6.975) -> i = 17..23 (x = 5.1 .. 6.9).
  ASSERT_EQ(r.anchors.size(), 7u);
  for (std::size_t k = 0; k < r.anchors.size(); ++k) {
    EXPECT_EQ(r.anchors[k].index, 17 + static_cast<int>(k));
    EXPECT_GE(index.nearestDistance(r.anchors[k].anchor), d_safe);
    if (k > 0) {
      EXPECT_GT(r.anchors[k].anchor.x(), r.anchors[k - 1].anchor.x());
    }
  }
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0], std::make_pair(16, 24));
}

TEST(FrontEnd, KeepsThePreviousGuideWhileItHoldsAndSearchesAgainWhenItIsBlocked) {
  const auto scene = scenes::rowWithObstacle(6.0);
  ObstacleIndex index;
  index.build(planar(scene.cloud));
  Eigen::Matrix2Xd q(2, 41);
  for (int i = 0; i < 41; ++i) q.col(i) = Eigen::Vector2d(0.3 * i, 0.0);
  const double d_safe = 0.725;
  FrontEnd fe(d_safe, 0.1, 0.1);
  fe.setObstacles(&index.points(), {-3.0, -3.0}, {15.0, 3.0});
  fe.beginCycle();
  const FrontEndResult first = fe.run(q, 3, 3, index, {});
  ASSERT_TRUE(first.feasible) << first.reason;
  ASSERT_EQ(first.searches, 1);
  ASSERT_EQ(first.guide_paths.size(), 1u);

  // Next cycle in a frame 0.3 m further on, the same control polygon: the guide still holds.
  fe.beginCycle({0.3, 0.0});
  index.setQueryOffset({0.3, 0.0});
  Eigen::Matrix2Xd q_next = q;
  for (int i = 0; i < 41; ++i) q_next.col(i).x() -= 0.3;
  const FrontEndResult kept = fe.run(q_next, 3, 3, index, {});
  ASSERT_TRUE(kept.feasible) << kept.reason;
  EXPECT_EQ(kept.searches, 0);
  EXPECT_EQ(kept.reused_guides, 1);
  EXPECT_EQ(kept.expansions, 0);
  ASSERT_EQ(kept.anchors.size(), first.anchors.size());
  for (const auto& a : kept.anchors) {
    EXPECT_GE(index.nearestDistance(a.anchor), d_safe);
  }
  // Same side of the obstacle, through the same interior vertices (planning frame).
  const auto& old_path = first.guide_paths[0];
  const auto& new_path = kept.guide_paths[0];
  ASSERT_EQ(new_path.size(), old_path.size());
  for (std::size_t i = 1; i + 1 < old_path.size(); ++i) {
    EXPECT_LT((new_path[i] + Eigen::Vector2d(0.3, 0.0) - old_path[i]).norm(), 1e-12);
  }

  // An obstacle appears on the kept guide's farthest vertex: A* searches again, around both.
  Eigen::Vector2d far = old_path[1];
  for (const auto& v : old_path) {
    if (std::abs(v.y()) > std::abs(far.y())) far = v;
  }
  auto cloud = scene.cloud;
  scenes::appendCylinder(cloud, far.x(), far.y(), 0.1);
  ObstacleIndex blocked;
  blocked.build(planar(cloud));
  fe.setObstacles(&blocked.points(), {-3.0, -3.0}, {15.0, 3.0});
  fe.beginCycle({0.3, 0.0});
  blocked.setQueryOffset({0.3, 0.0});
  const FrontEndResult searched = fe.run(q_next, 3, 3, blocked, {});
  ASSERT_TRUE(searched.feasible) << searched.reason;
  EXPECT_EQ(searched.reused_guides, 0);
  EXPECT_EQ(searched.searches, 1);
  EXPECT_GT(searched.expansions, 0);
  for (const auto& a : searched.anchors) EXPECT_GE(blocked.nearestDistance(a.anchor), d_safe);
}

TEST(GridAStar, PolylineClearanceIsTheLeastClearanceAlongThePathCappedAtTheInflation) {
  // One obstacle point at (0, 0.5); the inflation is 0.8 m. A path along y = 0 passes it at
  // 0.5 m (cell centres: within half a cell diagonal), one along y = -2 never comes within 0.8.
  const std::vector<Eigen::Vector2d> points{{0.0, 0.5}};
  InflatedOccupancy grid;
  grid.build(points, {-5.0, -5.0}, {5.0, 5.0}, 0.1, 0.8);
  const std::vector<Eigen::Vector2d> past{{-3.0, 0.0}, {0.0, 0.0}, {3.0, 0.0}};
  const double near = GridAStar::polylineClearance(grid, past);
  EXPECT_NEAR(near, 0.5, 0.5 * std::sqrt(2.0) * 0.1);
  EXPECT_DOUBLE_EQ(GridAStar::polylineClearance(grid, {{-3.0, -2.0}, {3.0, -2.0}}), 0.8);
  // Consistent with polylineClear: clear at the least clearance, not just above it.
  EXPECT_TRUE(GridAStar::polylineClear(grid, past, near));
  EXPECT_FALSE(GridAStar::polylineClear(grid, past, near + 1e-3));
}

TEST(FrontEnd, KeepsAGuideThroughAGapNarrowerThanTheInflation) {
  // The control polygon runs along y = 0 into a wall across it at x = 3; the only way on is a
  // gap between walls at y = 0.4 and y = 2.0, 0.8 m from both at its middle: inside the
  // inflation (0.7 + 0.2) but above d_safe, so two-tier A* takes it. Next cycle that guide is
  // as good as when it was found and is kept (it never keeps the full inflation, so a rule
  // asking for that would search again on every cycle).
  std::vector<Eigen::Vector2d> pts;
  for (double x = 2.0; x <= 4.0 + 1e-9; x += 0.05) {
    pts.emplace_back(x, 0.4);
    pts.emplace_back(x, 2.0);
  }
  for (double y = -3.0; y <= 0.4 + 1e-9; y += 0.05) pts.emplace_back(3.0, y);
  for (double y = 2.0; y <= 5.0 + 1e-9; y += 0.05) pts.emplace_back(3.0, y);
  ObstacleIndex index;
  index.build(pts);
  const double d_safe = 0.7;
  FrontEnd fe(d_safe, 0.1, 0.2);
  fe.setObstacles(&index.points(), {-1.0, -3.0}, {7.0, 5.0});
  Eigen::Matrix2Xd q(2, 31);
  for (int i = 0; i < 31; ++i) q.col(i) = Eigen::Vector2d(0.2 * i, 0.0);
  fe.beginCycle();
  const FrontEndResult first = fe.run(q, 3, 3, index, {});
  ASSERT_TRUE(first.feasible) << first.reason;
  ASSERT_EQ(first.searches, 1);
  ASSERT_EQ(first.guide_paths.size(), 1u);
  EXPECT_LT(GridAStar::polylineClearance(fe.occupancy(), first.guide_paths[0]), 0.9);

  fe.beginCycle({0.2, 0.0});
  index.setQueryOffset({0.2, 0.0});
  Eigen::Matrix2Xd q_next = q;
  for (int i = 0; i < 31; ++i) q_next.col(i).x() -= 0.2;
  const FrontEndResult kept = fe.run(q_next, 3, 3, index, {});
  ASSERT_TRUE(kept.feasible) << kept.reason;
  EXPECT_EQ(kept.searches, 0);
  EXPECT_EQ(kept.reused_guides, 1);
  ASSERT_FALSE(kept.anchors.empty());
  for (const auto& a : kept.anchors) {
    EXPECT_GE(index.nearestDistance(a.anchor), d_safe - 0.1 * std::sqrt(2.0) / 2.0)
        << a.anchor.transpose();
  }
}

TEST(FrontEnd, BlockedRowIsInfeasibleWithAReason) {
  const auto pts = planar(scenes::blockedRow(6.0).cloud);
  ObstacleIndex index;
  index.build(pts);
  Eigen::Matrix2Xd q(2, 41);
  for (int i = 0; i < 41; ++i) q.col(i) = Eigen::Vector2d(0.3 * i, 0.0);
  FrontEnd fe(0.725, 0.1, 0.1);
  fe.setObstacles(&index.points(), {-3.0, -3.0}, {15.0, 3.0});
  fe.beginCycle();
  const FrontEndResult r = fe.run(q, 3, 3, index, {});
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.failure, FrontEndFailure::kNoGuidePath);
  EXPECT_NE(r.reason.find("no collision-free guiding path"), std::string::npos);
}

TEST(PointAlongPolyline, InterpolatesByArcLength) {
  const std::vector<Eigen::Vector2d> l{{0, 0}, {1, 0}, {1, 3}};  // length 4
  EXPECT_LT((pointAlongPolyline(l, 0.5) - Eigen::Vector2d(1, 1)).norm(), 1e-12);
  EXPECT_LT((pointAlongPolyline(l, 0.125) - Eigen::Vector2d(0.5, 0)).norm(), 1e-12);
  EXPECT_LT((pointAlongPolyline(l, 2.0) - Eigen::Vector2d(1, 3)).norm(), 1e-12);
}

}  // namespace
}  // namespace orchard_nav::planner
