#include <gtest/gtest.h>

#include <cmath>

#include "hip_planner/global_planner.hpp"

using namespace hip_planner;

namespace {

// 20 x 20 m at 0.25 m with a wall at x in [9.5, 10.5] from y = 0 to y = 15.
OccupancyGrid walled() {
  OccupancyGrid g;
  g.resolution = 0.25;
  g.width = g.height = 80;
  g.data.assign(80 * 80, 0);
  for (int j = 0; j < 60; ++j) {
    for (int i = 38; i < 42; ++i) g.cell(i, j) = 1;
  }
  return g;
}

double length(const std::vector<Eigen::Vector2d>& path) {
  double l = 0;
  for (std::size_t k = 1; k < path.size(); ++k) l += (path[k] - path[k - 1]).norm();
  return l;
}

}  // namespace

TEST(GlobalPlanner, StraightLineWhenNothingIsInTheWay) {
  const auto path = planPath(walled(), {2, 18}, {18, 18});
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR(length(path), 16.0, 0.3);
  for (const auto& p : path) EXPECT_NEAR(p.y(), 18.1, 0.2);
}

TEST(GlobalPlanner, GoesAroundTheWallKeepingTheInflatedDistance) {
  const OccupancyGrid g = inflateObstacles(walled(), 0.5);
  const auto path = planPath(g, {5, 5}, {15, 5});
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR(path.front().x(), 5.1, 0.2);
  EXPECT_NEAR(path.back().x(), 15.1, 0.2);
  double top = 0;
  for (const auto& p : path) {
    top = std::max(top, p.y());
    // Never within 0.5 m of the wall (x in [9.5, 10.5], y < 15).
    if (p.y() < 15.0) {
      EXPECT_TRUE(p.x() < 9.5 - 0.5 || p.x() > 10.5 + 0.5) << p.transpose();
    }
  }
  EXPECT_GT(top, 15.0);  // over the wall's end
  // Around: 2 * (~10.5 up and down) + ~11 across, give or take the corners.
  EXPECT_GT(length(path), 25.0);
  EXPECT_LT(length(path), 29.0);
}

TEST(GlobalPlanner, UnreachableGoalGivesNoPath) {
  OccupancyGrid g = walled();
  for (int j = 60; j < 80; ++j) {
    for (int i = 38; i < 42; ++i) g.cell(i, j) = 1;  // close the gap
  }
  EXPECT_TRUE(planPath(g, {5, 5}, {15, 5}).empty());
  EXPECT_TRUE(planPath(g, {5, 5}, {50, 5}).empty());  // outside the grid
}

TEST(GlobalPlanner, ShortcutKeepsFewFreeLegsAroundTheWall) {
  const OccupancyGrid g = inflateObstacles(walled(), 0.5);
  const auto path = planPath(g, {5, 5}, {15, 5});
  const auto legs = shortcutPath(g, path);
  ASSERT_GE(legs.size(), 3u);  // it must turn at least once at the wall's end
  EXPECT_LT(legs.size(), 8u);
  EXPECT_LT(legs.size(), path.size() / 5);
  EXPECT_EQ(legs.front(), path.front());
  EXPECT_EQ(legs.back(), path.back());
  for (std::size_t k = 1; k < legs.size(); ++k) EXPECT_TRUE(segmentFree(g, legs[k - 1], legs[k]));
  EXPECT_LE(length(legs), length(path) + 1e-9);   // never longer than the staircase
  EXPECT_FALSE(segmentFree(g, {5, 5}, {15, 5}));  // through the wall
}
