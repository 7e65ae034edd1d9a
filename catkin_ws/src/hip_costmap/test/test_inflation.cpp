#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hip_costmap/inflation.hpp"

using namespace hip_costmap;

TEST(InflationCost, FollowsCostmap2dFormula) {
  InflationParams params;  // r_inscribed 0.33, radius 0.55, w 10
  EXPECT_EQ(inflationCost(0.0, params), kLethalCost);
  EXPECT_EQ(inflationCost(0.2, params), kInscribedCost);
  EXPECT_EQ(inflationCost(0.33, params), kInscribedCost);
  // 252 * exp(-10 * (0.43 - 0.33)) = 252 * e^-1 = 92.7 -> 92
  EXPECT_EQ(inflationCost(0.43, params), 92);
  // 252 * exp(-10 * 0.2) = 34.1 -> 34
  EXPECT_EQ(inflationCost(0.53, params), 34);
  EXPECT_EQ(inflationCost(0.56, params), kFreeCost);
}

TEST(Inflate, SingleObstacleGivesRadialProfile) {
  const int n = 21;
  const double res = 0.1;
  std::vector<std::uint8_t> grid(n * n, kFreeCost);
  grid[10 * n + 10] = kLethalCost;
  InflationParams params;
  auto out = inflate(grid, n, n, res, params);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double d = std::hypot(x - 10, y - 10) * res;
      EXPECT_EQ(out[y * n + x], inflationCost(d, params)) << "cell " << x << "," << y;
    }
  }
  EXPECT_EQ(out[10 * n + 10], kLethalCost);
  EXPECT_EQ(out[10 * n + 13], kInscribedCost);  // 0.3 m
  EXPECT_EQ(out[10 * n + 14], 125);             // 0.4 m: 252 * exp(-0.7) = 125.1
}

TEST(Inflate, TakesMaximumOverObstaclesAndKeepsUnknown) {
  const int w = 30, h = 5;
  std::vector<std::uint8_t> grid(w * h, kFreeCost);
  grid[2 * w + 5] = kLethalCost;
  grid[2 * w + 11] = kLethalCost;
  grid[2 * w + 25] = kUnknownCost;  // far from obstacles: stays unknown
  grid[2 * w + 7] = kUnknownCost;   // 0.2 m from an obstacle: inscribed
  grid[2 * w + 9] = kUnknownCost;   // 0.2 m from the other one: inscribed
  grid[0 * w + 16] = kUnknownCost;  // ~0.54 m away: not overwritten by a low cost
  InflationParams params;
  auto out = inflate(grid, w, h, 0.1, params);
  EXPECT_EQ(out[2 * w + 25], kUnknownCost);
  EXPECT_EQ(out[2 * w + 7], kInscribedCost);
  EXPECT_EQ(out[2 * w + 9], kInscribedCost);
  EXPECT_EQ(out[0 * w + 16], kUnknownCost);
  EXPECT_EQ(out[2 * w + 8], kInscribedCost);  // between both obstacles
  EXPECT_EQ(out[2 * w + 20], kFreeCost);
}

TEST(Inflate, RejectsWrongShapeAndBadParameters) {
  std::vector<std::uint8_t> grid(10, kFreeCost);
  EXPECT_THROW(inflate(grid, 3, 3, 0.1, InflationParams{}), std::invalid_argument);
  InflationParams params;
  params.inflation_radius = 0.1;  // below the inscribed radius
  EXPECT_THROW(inflate(grid, 5, 2, 0.1, params), std::invalid_argument);
}
