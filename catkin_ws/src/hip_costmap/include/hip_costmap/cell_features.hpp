// What the grass classifier reads of an obstacle cell: the shape of the map in and
// around it. Pure functions of the map's layers, so that training (through the Python
// module) and the costmap read the same numbers.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace hip_costmap {

// In this order: the column's top above the ground (m), its occupied voxels in the
// band, its voxels in the band that were hit once and missed since (rays passed
// through), the mean log-odds of its occupied ones; for windows of 3, 5, 9 and 13
// cells the share of obstacle cells, their mean top and the pass-through share
// (passed / (passed + occupied)); the top's standard deviation over 5 x 5 cells; the
// area (cells) and extent (cells, the longer side) of the cell's 8-connected blob of
// obstacle cells within the patch; its distance from the robot (m).
constexpr int kCellFeatures = 20;
constexpr int kRangeFeature = 19;  // the last: the cell's distance from the robot
const std::array<const char*, kCellFeatures>& cellFeatureNames();

// Per-cell column statistics of a w x h patch (row-major), what the windows sum.
struct PatchColumns {
  int w = 0, h = 0;
  std::vector<float> top, occupied, passed, log_odds;  // log_odds: mean of the occupied
  std::vector<std::uint8_t> obstacle;                  // the band's obstacle layer
};

// Features (kCellFeatures each, appended to `out`) of the patch cells `cells` (indices
// j * w + i), each at `range` m from the robot.
void cellFeatures(const PatchColumns& patch, const std::vector<int>& cells,
                  const std::vector<float>& range, std::vector<float>& out);

}  // namespace hip_costmap
