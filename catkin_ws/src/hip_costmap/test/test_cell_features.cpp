#include <gtest/gtest.h>

#include <algorithm>

#include "hip_costmap/cell_features.hpp"

using namespace hip_costmap;

namespace {

int index(const char* name) {
  const auto& names = cellFeatureNames();
  return static_cast<int>(std::find_if(names.begin(), names.end(),
                                       [&](const char* n) { return std::string(n) == name; }) -
                          names.begin());
}

// A 30 x 30 patch: a solid 8 x 8 block of obstacle cells (a bush) at (3..10, 3..10), 0.6 m
// tall, and single cells 3 apart (tufts) in the right half, 0.9 m tall, with voxels that
// rays passed through around them.
PatchColumns patch() {
  PatchColumns p;
  p.w = p.h = 30;
  const std::size_t n = 900;
  p.top.assign(n, 0.0f);
  p.occupied.assign(n, 0.0f);
  p.passed.assign(n, 0.0f);
  p.log_odds.assign(n, 0.0f);
  p.obstacle.assign(n, 0);
  for (int j = 3; j <= 10; ++j) {
    for (int i = 3; i <= 10; ++i) {
      p.obstacle[j * 30 + i] = 1, p.top[j * 30 + i] = 0.6f, p.occupied[j * 30 + i] = 2;
      p.log_odds[j * 30 + i] = 3.0f;
    }
  }
  for (int j = 16; j < 30; j += 3) {
    for (int i = 16; i < 30; i += 3) {
      p.obstacle[j * 30 + i] = 1, p.top[j * 30 + i] = 0.9f, p.occupied[j * 30 + i] = 1;
      p.log_odds[j * 30 + i] = 0.8f;
      p.passed[j * 30 + i + 1] = 3;
    }
  }
  return p;
}

}  // namespace

TEST(CellFeatures, ABushIsASolidBlobAndATuftAThinOne) {
  const PatchColumns p = patch();
  std::vector<float> out;
  cellFeatures(p, {6 * 30 + 6, 19 * 30 + 19}, {1.5f, 2.5f}, out);
  ASSERT_EQ(out.size(), 2u * kCellFeatures);
  const float* bush = out.data();
  const float* tuft = out.data() + kCellFeatures;
  EXPECT_FLOAT_EQ(bush[index("top")], 0.6f);
  EXPECT_FLOAT_EQ(bush[index("fill_5")], 1.0f);
  EXPECT_FLOAT_EQ(bush[index("blob_area")], 64.0f);
  EXPECT_FLOAT_EQ(bush[index("blob_extent")], 8.0f);
  EXPECT_FLOAT_EQ(bush[index("pass_share_9")], 0.0f);
  EXPECT_FLOAT_EQ(bush[index("range")], 1.5f);
  EXPECT_FLOAT_EQ(tuft[index("blob_area")], 1.0f);
  EXPECT_FLOAT_EQ(tuft[index("fill_3")], 1.0f / 9.0f);
  EXPECT_FLOAT_EQ(tuft[index("mean_top_3")], 0.9f);
  // Its own voxel and its neighbour's three passed: 3 of 4 in the 3 x 3 window.
  EXPECT_FLOAT_EQ(tuft[index("pass_share_3")], 0.75f);
  EXPECT_GT(tuft[index("top_spread_5")], bush[index("top_spread_5")]);
  EXPECT_FLOAT_EQ(tuft[index("range")], 2.5f);
}

TEST(CellFeatures, WindowsReadZeroBeyondThePatch) {
  const PatchColumns p = patch();
  std::vector<float> out;
  cellFeatures(p, {29 * 30 + 29}, {0.0f}, out);  // the corner: no tuft (they lie at 16, 19, .., 28)
  // Its 3 x 3 window holds the tuft at (28, 28) alone, and counts 9 cells: the 5 beyond
  // the patch read 0.
  EXPECT_FLOAT_EQ(out[index("fill_3")], 1.0f / 9.0f);
  EXPECT_FLOAT_EQ(out[index("blob_area")], 0.0f);
}
