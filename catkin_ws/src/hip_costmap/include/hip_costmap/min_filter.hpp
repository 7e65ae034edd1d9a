// The minimum over each cell's square neighbourhood of a grid: the local ground (the
// lowest occupied level near a cell) of the traversability map.
#pragma once

#include <cstdint>
#include <vector>

namespace hip_costmap {

// Minimum over the (2r+1)^2 neighbourhood of each cell of an n x n row-major grid;
// cells beyond the grid count as 255 (kNoLevel: no value).
std::vector<std::uint8_t> minFilter(const std::vector<std::uint8_t>& in, int n, int r);

}  // namespace hip_costmap
