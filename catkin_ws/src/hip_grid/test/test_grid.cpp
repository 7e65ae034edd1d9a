#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "hip_grid/grid.hpp"

using hip_grid::Grid;

namespace {

// 4 x 3 cells of 0.5 m with cell (0, 0)'s corner at (-1, 2).
Grid<std::uint8_t> small() {
  Grid<std::uint8_t> g;
  g.origin = {-1.0, 2.0};
  g.resolution = 0.5;
  g.width = 4;
  g.height = 3;
  g.data.assign(g.cells(), 0);
  return g;
}

}  // namespace

TEST(Grid, RowMajorWithXFastest) {
  Grid<std::uint8_t> g = small();
  EXPECT_EQ(g.cells(), 12u);
  EXPECT_EQ(g.index(0, 0), 0u);
  EXPECT_EQ(g.index(3, 0), 3u);
  EXPECT_EQ(g.index(1, 2), 9u);
  g.cell(1, 2) = 7;
  EXPECT_EQ(g.data[9], 7);
  for (std::size_t k = 0; k < g.cells(); ++k) {
    int i, j;
    g.cellOfIndex(k, i, j);
    EXPECT_EQ(g.index(i, j), k);
  }
}

TEST(Grid, InsideIsTheWidthByHeightCells) {
  const Grid<std::uint8_t> g = small();
  EXPECT_TRUE(g.inside(0, 0));
  EXPECT_TRUE(g.inside(3, 2));
  EXPECT_FALSE(g.inside(-1, 0));
  EXPECT_FALSE(g.inside(0, -1));
  EXPECT_FALSE(g.inside(4, 0));
  EXPECT_FALSE(g.inside(0, 3));
}

TEST(Grid, CellOfFloorsAlsoOutsideTheGrid) {
  const Grid<std::uint8_t> g = small();
  int i, j;
  EXPECT_TRUE(g.cellOf({-1.0, 2.0}, i, j));  // a cell holds its lower edges
  EXPECT_EQ(i, 0);
  EXPECT_EQ(j, 0);
  EXPECT_TRUE(g.cellOf({-0.01, 2.49}, i, j));
  EXPECT_EQ(i, 1);
  EXPECT_EQ(j, 0);
  EXPECT_TRUE(g.cellOf({0.99, 3.49}, i, j));
  EXPECT_EQ(i, 3);
  EXPECT_EQ(j, 2);
  // Outside: floor, not truncation towards zero, so just below the grid is -1.
  EXPECT_FALSE(g.cellOf({-1.01, 1.99}, i, j));
  EXPECT_EQ(i, -1);
  EXPECT_EQ(j, -1);
  EXPECT_FALSE(g.cellOf({1.0, 3.5}, i, j));  // the upper edges belong to the next cell
  EXPECT_EQ(i, 4);
  EXPECT_EQ(j, 3);
  EXPECT_FALSE(g.cellOf({-3.2, 10.0}, i, j));
  EXPECT_EQ(i, -5);
  EXPECT_EQ(j, 16);
}

TEST(Grid, CellCenterIsInItsCell) {
  const Grid<std::uint8_t> g = small();
  EXPECT_TRUE(g.cellCenter(0, 0).isApprox(Eigen::Vector2d(-0.75, 2.25)));
  EXPECT_TRUE(g.cellCenter(3, 2).isApprox(Eigen::Vector2d(0.75, 3.25)));
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      int ci, cj;
      ASSERT_TRUE(g.cellOf(g.cellCenter(i, j), ci, cj));
      EXPECT_EQ(ci, i);
      EXPECT_EQ(cj, j);
    }
  }
}

TEST(Grid, ValuesOfAnyType) {
  Grid<float> g;
  g.width = 2;
  g.height = 2;
  g.data = {0.f, 1.f, 2.f, 3.f};
  EXPECT_EQ(g.cell(1, 1), 3.f);
  EXPECT_EQ(g.cell(0, 1), 2.f);
}

TEST(NearestCell, ItselfWhenWanted) {
  const Grid<std::uint8_t> g = small();
  int i = 1, j = 1;
  EXPECT_TRUE(hip_grid::nearestCell(g, i, j, 1.0, [](int, int) { return true; }));
  EXPECT_EQ(i, 1);
  EXPECT_EQ(j, 1);
}

TEST(NearestCell, TheClosestWantedWithinTheRadius) {
  Grid<std::uint8_t> g = small();
  g.cell(3, 2) = 1;
  g.cell(2, 0) = 1;
  const auto wanted = [&g](int i, int j) { return g.inside(i, j) && g.cell(i, j) != 0; };
  int i = 0, j = 0;
  EXPECT_TRUE(hip_grid::nearestCell(g, i, j, 1.0, wanted));  // 2 cells = 1 m away
  EXPECT_EQ(i, 2);
  EXPECT_EQ(j, 0);
  i = 0;
  j = 0;
  EXPECT_FALSE(hip_grid::nearestCell(g, i, j, 0.5, wanted));  // nothing within 1 cell
  EXPECT_EQ(i, 0);
  EXPECT_EQ(j, 0);
}

TEST(NearestCell, TiesGoToTheFirstInRowOrder) {
  const Grid<std::uint8_t> g = small();
  int i = 1, j = 1;
  // (0, 1) and (2, 1) and (1, 0) and (1, 2) are all one cell away: (1, 0) comes first.
  EXPECT_TRUE(hip_grid::nearestCell(
      g, i, j, 0.5, [](int ci, int cj) { return std::abs(ci - 1) + std::abs(cj - 1) == 1; }));
  EXPECT_EQ(i, 1);
  EXPECT_EQ(j, 0);
}
