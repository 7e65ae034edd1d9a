#include <gtest/gtest.h>

#include "hip_planner/global_lethal_layer.hpp"

using namespace hip_planner;

namespace {

// A 4 x 4 m window at 0.1 m whose lower-left corner is `origin`, `blocked` at `p`.
OccupancyGrid window(const Eigen::Vector2d& origin, const Eigen::Vector2d& p) {
  OccupancyGrid g;
  g.resolution = 0.1;
  g.origin = origin;
  g.width = g.height = 40;
  g.data.assign(g.cells(), 0);
  int i, j;
  if (g.cellOf(p, i, j)) g.cell(i, j) = 1;
  return g;
}

bool blockedAt(const OccupancyGrid& g, const Eigen::Vector2d& p) {
  int i, j;
  return g.cellOf(p, i, j) && g.cell(i, j) != 0;
}

}  // namespace

TEST(GlobalLethalLayer, KeepsWhatLeftTheWindowAndTheNewWindowOverwritesItsPart) {
  GlobalLethalLayer layer(1.0);
  EXPECT_TRUE(layer.empty());
  layer.merge(window({0, 0}, {0.55, 0.55}));
  EXPECT_TRUE(blockedAt(layer.grid(), {0.55, 0.55}));
  EXPECT_EQ(layer.grid().width, 60);  // 4 m and 1 m a side
  // The window moved 3 m east: the old cell is outside it now and is remembered.
  layer.merge(window({3, 0}, {6.05, 2.05}));
  EXPECT_TRUE(blockedAt(layer.grid(), {0.55, 0.55}));
  EXPECT_TRUE(blockedAt(layer.grid(), {6.05, 2.05}));
  EXPECT_LE(layer.grid().origin.x(), -1.0 + 1e-9);
  EXPECT_GE(layer.grid().origin.x() + layer.grid().width * 0.1, 8.0 - 1e-9);
  // Back over the first cell, now seen free: cleared.
  layer.merge(window({0, 0}, {3.95, 3.95}));
  EXPECT_FALSE(blockedAt(layer.grid(), {0.55, 0.55}));
  EXPECT_TRUE(blockedAt(layer.grid(), {6.05, 2.05}));
  EXPECT_TRUE(blockedAt(layer.grid(), {3.95, 3.95}));
  // Growing west and south keeps every cell where it was.
  layer.merge(window({-6, -6}, {-5.95, -5.95}));
  EXPECT_TRUE(blockedAt(layer.grid(), {6.05, 2.05}));
  EXPECT_TRUE(blockedAt(layer.grid(), {3.95, 3.95}));
  EXPECT_TRUE(blockedAt(layer.grid(), {-5.95, -5.95}));
  int set = 0;
  for (std::uint8_t v : layer.grid().data) set += v != 0;
  EXPECT_EQ(set, 3);
}

TEST(GlobalLethalLayer, AWindowOffItsLatticeRestartsIt) {
  GlobalLethalLayer layer(1.0);
  layer.merge(window({0, 0}, {0.55, 0.55}));
  layer.merge(window({0.05, 0}, {1.05, 1.05}));  // half a cell off: a reset costmap
  EXPECT_FALSE(blockedAt(layer.grid(), {0.55, 0.55}));
  EXPECT_TRUE(blockedAt(layer.grid(), {1.05, 1.05}));
  layer.clear();
  EXPECT_TRUE(layer.empty());
}
