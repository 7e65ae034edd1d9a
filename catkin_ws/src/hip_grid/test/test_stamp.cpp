#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "hip_grid/stamp.hpp"

using hip_grid::discKernel;
using hip_grid::stampDisc;

namespace {

// Every offset, its distance as the value.
std::optional<double> any(double distance) { return distance; }

}  // namespace

TEST(DiscKernel, HoldsTheSquareInRowOrderWithDistancesInMetres) {
  const auto kernel = discKernel(1, 0.5, any);
  ASSERT_EQ(kernel.size(), 9u);
  EXPECT_EQ(kernel.front().di, -1);
  EXPECT_EQ(kernel.front().dj, -1);
  EXPECT_EQ(kernel[1].di, 0);  // di fastest
  EXPECT_EQ(kernel[1].dj, -1);
  EXPECT_DOUBLE_EQ(kernel[1].value, 0.5);
  EXPECT_DOUBLE_EQ(kernel[4].value, 0.0);  // the centre
  EXPECT_DOUBLE_EQ(kernel.back().value, std::sqrt(2.0) * 0.5);
}

TEST(DiscKernel, LeavesOutWhatTheWeightRefusesAndIsEmptyBelowRadiusZero) {
  // Within 1 m at 0.5 m a cell: the 5 x 5 square less its 4 corners and the 8
  // cells beside them (hypot(2, 1) * 0.5 = 1.118 m).
  const auto disc = discKernel(2, 0.5, [](double d) -> std::optional<int> {
    if (d > 1.0) return std::nullopt;
    return 1;
  });
  EXPECT_EQ(disc.size(), 13u);
  for (const auto& k : disc) EXPECT_LE(std::hypot(k.di, k.dj) * 0.5, 1.0);
  EXPECT_TRUE(discKernel(-1, 0.5, any).empty());
  EXPECT_EQ(discKernel(0, 0.5, any).size(), 1u);
}

TEST(StampDisc, VisitsTheDiscAroundEachSourceClippedToTheGrid) {
  const int w = 5, h = 4;
  std::vector<int> src(w * h, 0);
  src[0] = 1;          // corner (0, 0)
  src[2 * w + 3] = 1;  // (3, 2): its whole square inside
  std::vector<std::pair<std::size_t, double>> visits;
  stampDisc(
      w, h, 1.0, 1, [&src](std::size_t k) { return src[k] != 0; }, any,
      [&visits](std::size_t k, double d) {
        visits.push_back({k, d});
      });
  // The corner keeps 4 of its 9 cells, (3, 2) all 9; sources in row order.
  ASSERT_EQ(visits.size(), 13u);
  EXPECT_EQ(visits[0].first, 0u);
  EXPECT_DOUBLE_EQ(visits[0].second, 0.0);
  EXPECT_EQ(visits[3].first, static_cast<std::size_t>(w + 1));
  EXPECT_DOUBLE_EQ(visits[3].second, std::sqrt(2.0));
  EXPECT_EQ(visits[4].first, static_cast<std::size_t>(1 * w + 2));  // (2, 1)
  EXPECT_EQ(visits.back().first, static_cast<std::size_t>(3 * w + 4));
  for (const auto& v : visits) EXPECT_LT(v.first, static_cast<std::size_t>(w * h));
}

TEST(StampDisc, CombinesOverlappingStampsAsTheCallerSays) {
  // Two sources 3 cells apart, value 10 - distance, the maximum kept: between
  // them each cell holds the value of the nearer source.
  const int w = 7, h = 1;
  std::vector<int> src(w, 0);
  src[1] = src[4] = 1;
  std::vector<double> out(w, 0.0);
  stampDisc(
      w, h, 0.1, 3, [&src](std::size_t k) { return src[k] != 0; },
      [](double d) -> std::optional<double> { return 10.0 - d; },
      [&out](std::size_t k, double v) { out[k] = std::max(out[k], v); });
  const std::vector<double> want = {9.9, 10.0, 9.9, 9.9, 10.0, 9.9, 9.8};
  for (int i = 0; i < w; ++i) EXPECT_NEAR(out[i], want[i], 1e-12) << "cell " << i;
}

TEST(StampDisc, NothingWithoutSourcesOrOnAnEmptyGrid) {
  int calls = 0;
  const auto count = [&calls](std::size_t, double) { ++calls; };
  stampDisc(
      4, 4, 1.0, 2, [](std::size_t) { return false; }, any, count);
  stampDisc(
      0, 0, 1.0, 2, [](std::size_t) { return true; }, any, count);
  EXPECT_EQ(calls, 0);
}

TEST(StampDisc, ASurroundedSourceStampsItsOwnCellOnly) {
  const int w = 5, h = 5;
  std::vector<int> src(w * h, 0);
  for (int j = 1; j <= 3; ++j) {
    for (int i = 1; i <= 3; ++i) src[j * w + i] = 1;  // a 3 x 3 block around (2, 2)
  }
  int from_centre = 0;
  stampDisc(
      w, h, 1.0, 1, [&src](std::size_t k) { return src[k] != 0; },
      [](double d) -> std::optional<double> { return 5.0 - d; },
      [&](std::size_t k, double v) { from_centre += k == 12u && v == 5.0; });
  EXPECT_EQ(from_centre, 1);  // (2, 2) still gets its own value
}

// With a weight that falls with the distance and the maximum kept, skipping the
// surrounded sources changes nothing: against every source stamping its whole disc.
TEST(StampDisc, SkippingSurroundedSourcesKeepsTheMaximum) {
  const int w = 60, h = 50, r = 5;
  std::mt19937 rng(7);
  std::bernoulli_distribution blob(0.5);
  std::vector<int> src(w * h, 0);
  for (int j = 10; j < 40; ++j) {
    for (int i = 5; i < 55; ++i) src[j * w + i] = blob(rng) || (i > 20 && i < 35);
  }
  const auto weight = [](double d) -> std::optional<int> {
    if (d > 0.5) return std::nullopt;
    return static_cast<int>(250 * std::exp(-6 * d));
  };
  std::vector<int> got(w * h, -1), want(w * h, -1);
  stampDisc(
      w, h, 0.1, r, [&src](std::size_t k) { return src[k] != 0; }, weight,
      [&got](std::size_t k, int v) { got[k] = std::max(got[k], v); });
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (!src[j * w + i]) continue;
      for (const auto& k : discKernel(r, 0.1, weight)) {
        const int ti = i + k.di, tj = j + k.dj;
        if (ti >= 0 && tj >= 0 && ti < w && tj < h)
          want[tj * w + ti] = std::max(want[tj * w + ti], k.value);
      }
    }
  }
  EXPECT_EQ(got, want);
}
