#include "hip_costmap/obstacle_layer.hpp"

#include <algorithm>
#include <cmath>

#include "hip_costmap/min_filter.hpp"

namespace hip_costmap {

void markSlopes(const std::vector<std::uint8_t>& ground, int n, const CostmapParams& params,
                std::vector<std::uint8_t>& obstacles) {
  const int k =
      std::max(1, static_cast<int>(std::lround(0.5 * params.slope_baseline / params.resolution)));
  const double limit = std::tan(params.max_slope * M_PI / 180.0);
  const double limit_squared_low = limit * limit * (1 - 1e-9),
               limit_squared_high = limit * limit * (1 + 1e-9);
  auto at = [&](int i, int j) {
    return i < 0 || j < 0 || i >= n || j >= n ? kNoLevel : ground[j * n + i];
  };
  // Rise per cell along one axis: a central difference where both sides have ground,
  // else the one-sided one; NaN where neither has.
  auto gradient = [&](int i, int j, int di, int dj) {
    const int c = at(i, j), a = at(i - di * k, j - dj * k), b = at(i + di * k, j + dj * k);
    if (a != kNoLevel && b != kNoLevel) return (b - a) / (2.0 * k);
    if (b != kNoLevel) return (b - c) / static_cast<double>(k);
    if (a != kNoLevel) return (c - a) / static_cast<double>(k);
    return static_cast<double>(NAN);
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (at(i, j) == kNoLevel) continue;
      const double gx0 = gradient(i, j, 1, 0), gy0 = gradient(i, j, 0, 1);
      const double gx = std::isnan(gx0) ? 0.0 : gx0, gy = std::isnan(gy0) ? 0.0 : gy0;
      // hypot(gx, gy) > limit, with hypot (slow) only where the square is too near to tell.
      const double squared = gx * gx + gy * gy;
      if (squared < limit_squared_low) continue;
      if (squared > limit_squared_high || std::hypot(gx, gy) > limit) obstacles[j * n + i] = 1;
    }
  }
}

std::vector<std::uint8_t> obstacleLayer(const std::vector<ColumnBits>& columns,
                                        const std::vector<std::uint8_t>& lowest,
                                        const std::vector<std::uint8_t>& top, int n,
                                        const CostmapParams& params) {
  std::vector<std::uint8_t> ground;
  std::vector<std::uint8_t> obstacles = bandObstacles(columns, lowest, top, n, params, ground);
  if (params.max_slope > 0) markSlopes(ground, n, params, obstacles);
  return obstacles;
}

std::vector<std::uint8_t> bandObstacles(const std::vector<ColumnBits>& columns,
                                        const std::vector<std::uint8_t>& lowest,
                                        const std::vector<std::uint8_t>& top, int n,
                                        const CostmapParams& params,
                                        std::vector<std::uint8_t>& ground) {
  const int tiles = (n + 7) / 8;
  const std::size_t cells = static_cast<std::size_t>(n) * n;
  // Local ground: the lowest level within ground_window. Where that is far above
  // the lowest level within overhang_window, the column sees only an overhang (a
  // canopy whose ground the LiDAR did not reach) and the wider ground counts.
  const double res = params.resolution;
  const std::vector<std::uint8_t> near =
      minFilter(lowest, n, static_cast<int>(std::lround(params.ground_window / res)));
  const std::vector<std::uint8_t> wide =
      minFilter(lowest, n, static_cast<int>(std::lround(params.overhang_window / res)));
  const int step = static_cast<int>(std::lround(params.overhang_step / res));
  ground.assign(cells, kNoLevel);
  for (std::size_t c = 0; c < cells; ++c) {
    ground[c] = (near[c] != kNoLevel && wide[c] != kNoLevel && near[c] - wide[c] > step) ? wide[c]
                                                                                         : near[c];
  }
  const int lo = static_cast<int>(std::ceil(params.band_min / params.resolution - 1e-9));
  const int hi = static_cast<int>(std::floor(params.band_max / params.resolution + 1e-9));
  std::vector<std::uint8_t> obstacles(cells, 0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int c = j * n + i;
      // Only columns reaching into the band are loaded.
      if (ground[c] == kNoLevel || top[c] == kNoLevel || top[c] < ground[c] + lo) continue;
      obstacles[c] =
          (columns[tiledIndex(i, j, tiles)] & levelMask(ground[c] + lo, ground[c] + hi)) ? 1 : 0;
    }
  }
  return obstacles;
}

}  // namespace hip_costmap
