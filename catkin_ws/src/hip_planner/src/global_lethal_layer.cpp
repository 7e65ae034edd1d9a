#include "hip_planner/global_lethal_layer.hpp"

#include <algorithm>
#include <cmath>

namespace hip_planner {

namespace {

// The whole number of cells `d` metres make, when it is one (within 1 % of a cell).
bool wholeCells(double d, double resolution, long& cells) {
  const double c = d / resolution;
  cells = std::lround(c);
  return std::abs(c - static_cast<double>(cells)) < 0.01;
}

}  // namespace

void GlobalLethalLayer::merge(const OccupancyGrid& window) {
  if (window.width <= 0 || window.height <= 0) return;
  long di = 0, dj = 0;
  const bool aligned = !empty() && window.resolution == grid_.resolution &&
                       wholeCells(window.origin.x() - grid_.origin.x(), grid_.resolution, di) &&
                       wholeCells(window.origin.y() - grid_.origin.y(), grid_.resolution, dj);
  if (!aligned) grid_ = OccupancyGrid();
  if (empty() || di < 0 || dj < 0 || di + window.width > grid_.width ||
      dj + window.height > grid_.height) {
    // Grow to the union of the layer and the window, plus the margin on each side.
    const long m = std::lround(margin_ / window.resolution);
    const long lo_i = std::min(0L, empty() ? 0L : di) - m;
    const long lo_j = std::min(0L, empty() ? 0L : dj) - m;
    const long hi_i = std::max<long>(empty() ? window.width : grid_.width, di + window.width) + m;
    const long hi_j =
        std::max<long>(empty() ? window.height : grid_.height, dj + window.height) + m;
    OccupancyGrid grown;
    grown.resolution = window.resolution;
    const Eigen::Vector2d base = empty() ? window.origin : grid_.origin;
    grown.origin = base + window.resolution * Eigen::Vector2d(lo_i, lo_j);
    grown.width = static_cast<int>(hi_i - lo_i);
    grown.height = static_cast<int>(hi_j - lo_j);
    grown.data.assign(grown.cells(), 0);
    if (!empty()) {
      for (int j = 0; j < grid_.height; ++j) {
        std::copy_n(
            grid_.data.begin() + grid_.index(0, j), grid_.width,
            grown.data.begin() + grown.index(static_cast<int>(-lo_i), static_cast<int>(j - lo_j)));
      }
    }
    if (empty()) di = dj = 0;
    di -= lo_i;
    dj -= lo_j;
    grid_ = std::move(grown);
  }
  for (int j = 0; j < window.height; ++j) {
    std::copy_n(window.data.begin() + window.index(0, j), window.width,
                grid_.data.begin() + grid_.index(static_cast<int>(di), static_cast<int>(dj) + j));
  }
}

}  // namespace hip_planner
