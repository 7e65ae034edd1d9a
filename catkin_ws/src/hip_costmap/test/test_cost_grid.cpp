#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hip_costmap/cost_grid.hpp"
#include "hip_costmap/inflation.hpp"

using namespace hip_costmap;

TEST(Normalize, IsTheSoftmaxScaledByAlpha) {
  // 2x2 grid: C' = 0, 1, 2, unknown (as 0).
  const std::vector<std::uint8_t> raw{0, 1, 2, kUnknownCost};
  NormalizationParams params;  // alpha 6.4, T = 1, unknown as 0
  const CostGrid g = normalize(raw, 2, 2, Eigen::Vector2d(0, 0), 1.0, params);
  const double z = 1 + std::exp(1.0) + std::exp(2.0) + 1;
  EXPECT_NEAR(g.data[0], 6.4 / z, 1e-6);
  EXPECT_NEAR(g.data[1], 6.4 * std::exp(1.0) / z, 1e-6);
  EXPECT_NEAR(g.data[2], 6.4 * std::exp(2.0) / z, 1e-6);
  EXPECT_NEAR(g.data[3], 6.4 / z, 1e-6);
  EXPECT_NEAR(g.data[0] + g.data[1] + g.data[2] + g.data[3], 6.4, 1e-5);
  EXPECT_FLOAT_EQ(g.max_cost, 6.4f);
  EXPECT_FLOAT_EQ(g.outside_cost, g.data[3]);
}

TEST(Normalize, WithoutTheGridSoftmaxEveryLethalCellCostsAlpha) {
  // Three lethal cells, one inscribed (253), free and unknown: the sum no longer matters.
  const std::vector<std::uint8_t> raw{kLethalCost, kLethalCost, kLethalCost, 253, 0, kUnknownCost};
  NormalizationParams params;
  params.grid_softmax = false;
  const CostGrid g = normalize(raw, 3, 2, Eigen::Vector2d(0, 0), 1.0, params);
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(g.data[k], 6.4f);
  EXPECT_NEAR(g.data[3], 6.4 * std::exp(-1.0), 1e-5);
  EXPECT_NEAR(g.data[4], 6.4 * std::exp(-254.0), 1e-30);
  EXPECT_FLOAT_EQ(g.data[5], g.data[4]);  // unknown as free
  // The grid softmax spreads alpha over the three instead.
  params.grid_softmax = true;
  EXPECT_LT(normalize(raw, 3, 2, Eigen::Vector2d(0, 0), 1.0, params).data[0], 6.4f / 2.9f);
}

TEST(Normalize, TemperatureScalesCPrime) {
  const std::vector<std::uint8_t> raw{0, 100};
  NormalizationParams params;
  params.temperature = 50.0;
  const CostGrid g = normalize(raw, 2, 1, Eigen::Vector2d(0, 0), 1.0, params);
  EXPECT_NEAR(g.data[1] / g.data[0], std::exp(2.0), 1e-4);
}

TEST(Normalize, NoNanOrInfAndBoundedByAlphaForAllInputs) {
  // Every C' value 0..254, many lethal cells, a single lethal cell, all free, all unknown.
  std::vector<std::vector<std::uint8_t>> grids;
  std::vector<std::uint8_t> all(255);
  for (int c = 0; c < 255; ++c) all[c] = static_cast<std::uint8_t>(c);
  grids.push_back(all);
  grids.push_back(std::vector<std::uint8_t>(10000, kLethalCost));
  std::vector<std::uint8_t> one(10000, kFreeCost);
  one[77] = kLethalCost;
  grids.push_back(one);
  grids.push_back(std::vector<std::uint8_t>(400, kFreeCost));
  grids.push_back(std::vector<std::uint8_t>(400, kUnknownCost));
  for (const double t : {0.01, 1.0, 1000.0}) {
    for (const auto& raw : grids) {
      NormalizationParams params;
      params.temperature = t;
      const CostGrid g =
          normalize(raw, static_cast<int>(raw.size()), 1, Eigen::Vector2d(0, 0), 0.1, params);
      double sum = 0;
      for (float c : g.data) {
        ASSERT_TRUE(std::isfinite(c));
        ASSERT_GE(c, 0.f);
        ASSERT_LE(c, 6.4f * (1 + 1e-6f));
        sum += c;
      }
      EXPECT_NEAR(sum, 6.4, 1e-3);
    }
  }
  // One lethal cell among free ones takes (almost) all of alpha.
  const CostGrid g = normalize(one, 10000, 1, Eigen::Vector2d(0, 0), 0.1, NormalizationParams{});
  EXPECT_NEAR(g.data[77], 6.4, 1e-6);
}

TEST(CostGrid, NearestCellLookupAndOutside) {
  const std::vector<std::uint8_t> raw{0, 254, 0, 0, 0, 0};  // 3 x 2
  const CostGrid g = normalize(raw, 3, 2, Eigen::Vector2d(-1.0, 2.0), 0.5, NormalizationParams{});
  EXPECT_EQ(g.at(-0.5 + 0.01, 2.01), g.data[1]);
  EXPECT_EQ(g.at(-0.01, 2.49), g.data[1]);
  EXPECT_EQ(g.at(0.01, 2.49), g.data[2]);
  EXPECT_EQ(g.at(0.6, 2.2), g.outside_cost);
  std::vector<float> out;
  g.costs({{-0.4, 2.1}, {-0.9, 2.9}, {5.0, 5.0}}, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], g.data[1]);
  EXPECT_EQ(out[1], g.data[3]);
  EXPECT_EQ(out[2], g.outside_cost);
}

TEST(Normalize, RejectsBadInput) {
  EXPECT_THROW(normalize({0, 1, 2}, 2, 2, Eigen::Vector2d(0, 0), 1.0, NormalizationParams{}),
               std::invalid_argument);
  NormalizationParams params;
  params.temperature = 0.0;
  EXPECT_THROW(normalize({0}, 1, 1, Eigen::Vector2d(0, 0), 1.0, params), std::invalid_argument);
}
