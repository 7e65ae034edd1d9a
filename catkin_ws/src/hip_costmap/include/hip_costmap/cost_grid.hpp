// The normalised geometric cost C_costmap(x, y) on a 2D grid, and the transform
// from costmap_2d values C' (0..254, 255 unknown) to it. The paper's formula:
//   C = alpha * exp(C'/T) / sum_cells exp(C'/T)          (grid_softmax, the default)
// computed stably (shifted by the maximum), so no cell exceeds alpha; but with n
// lethal cells in the grid each costs only ~alpha/n. The paper's stated intent,
// "its maximum value corresponds to eta/H", is the other mode:
//   C = alpha * exp((C' - 254)/T)                        (grid_softmax false)
// a lethal cell costs alpha whatever else the grid holds, a free one ~0.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hip_grid/grid.hpp"

namespace hip_costmap {

struct NormalizationParams {
  double alpha = 6.4;        // upper bound of a cell's cost: eta / H (paper Table I)
  double temperature = 1.0;  // T: C' is divided by it before the softmax
  int unknown_value = 0;     // C' used for unknown (255) cells: 0 treats them as free
  bool grid_softmax = true;  // the paper's formula; false: a lethal cell costs alpha (see above)

  void validate() const;  // throws std::invalid_argument naming the field
};

// C_costmap per cell; origin in the grid's frame (odom).
struct CostGrid : hip_grid::Grid<float> {
  float max_cost = 0.f;      // alpha: the largest value a cell can take
  float outside_cost = 0.f;  // what positions outside the grid cost (that of unknown cells)

  // Cost of the cell containing (x, y) (nearest-cell lookup: the planner sums
  // costs over positions, and a cell is what the costmap knows).
  float at(double x, double y) const;
  // Per-position costs of `positions` (any number, e.g. K trajectories x H
  // positions flattened), written to `out` in the same order.
  void costs(const std::vector<Eigen::Vector2d>& positions, std::vector<float>& out) const;
};

// C' grid -> C grid, with the same geometry given by origin/resolution/width/height.
CostGrid normalize(const std::vector<std::uint8_t>& raw, int width, int height,
                   const Eigen::Vector2d& origin, double resolution,
                   const NormalizationParams& params);

}  // namespace hip_costmap
