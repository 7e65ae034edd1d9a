// The traversability map's obstacle layer from its columns: occupied voxels in a height
// band above the local ground (the paper's rule; the ground is the lowest level near
// a cell, or a wider one under an overhang) and, ours, cells whose ground rises
// steeper than max_slope. Pure functions of the columns and the parameters.
#pragma once

#include <cstdint>
#include <vector>

#include "hip_costmap/column_bits.hpp"
#include "hip_costmap/costmap_params.hpp"

namespace hip_costmap {

// The height band's obstacles alone (no slopes), with each cell's local ground level
// (kNoLevel: none) in `ground`: what obstacleLayer marks slopes on.
std::vector<std::uint8_t> bandObstacles(const std::vector<ColumnBits>& columns,
                                        const std::vector<std::uint8_t>& lowest,
                                        const std::vector<std::uint8_t>& top, int n,
                                        const CostmapParams& params,
                                        std::vector<std::uint8_t>& ground);

// 1 per obstacle cell of an n x n grid (row-major). `columns` in tiledIndex order;
// `lowest` and `top`: per cell (row-major) the lowest and highest occupied level
// (kNoLevel: none).
std::vector<std::uint8_t> obstacleLayer(const std::vector<ColumnBits>& columns,
                                        const std::vector<std::uint8_t>& lowest,
                                        const std::vector<std::uint8_t>& top, int n,
                                        const CostmapParams& params);

// Marks the cells of `ground` (levels, kNoLevel: none) steeper than params.max_slope,
// measured across params.slope_baseline.
void markSlopes(const std::vector<std::uint8_t>& ground, int n, const CostmapParams& params,
                std::vector<std::uint8_t>& obstacles);

}  // namespace hip_costmap
