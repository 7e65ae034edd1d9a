#include "hip_costmap/cost_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hip_costmap/inflation.hpp"

namespace hip_costmap {

void NormalizationParams::validate() const {
  if (!(alpha > 0.0) || !std::isfinite(alpha)) {
    throw std::invalid_argument("normalization: alpha must be positive, got " +
                                std::to_string(alpha));
  }
  if (!(temperature > 0.0) || !std::isfinite(temperature)) {
    throw std::invalid_argument("normalization: temperature must be positive, got " +
                                std::to_string(temperature));
  }
  if (unknown_value < 0 || unknown_value > kLethalCost) {
    throw std::invalid_argument("normalization: unknown_value must be in 0..254, got " +
                                std::to_string(unknown_value));
  }
}

float CostGrid::at(double x, double y) const {
  int i, j;
  return cellOf(Eigen::Vector2d(x, y), i, j) ? cell(i, j) : outside_cost;
}

void CostGrid::costs(const std::vector<Eigen::Vector2d>& positions, std::vector<float>& out) const {
  out.resize(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k)
    out[k] = at(positions[k].x(), positions[k].y());
}

CostGrid normalize(const std::vector<std::uint8_t>& raw, int width, int height,
                   const Eigen::Vector2d& origin, double resolution,
                   const NormalizationParams& params) {
  params.validate();
  if (width <= 0 || height <= 0 || raw.size() != static_cast<std::size_t>(width) * height) {
    throw std::invalid_argument("normalize: grid has " + std::to_string(raw.size()) +
                                " cells, expected width*height = " + std::to_string(width) + "*" +
                                std::to_string(height));
  }
  // C' takes at most 256 values: count them, and the softmax needs only 256
  // exponentials, each shifted by the largest C' present so none overflows.
  std::array<std::size_t, 256> count{};
  for (std::uint8_t c : raw) ++count[c];
  auto value = [&](int c) { return c == kUnknownCost ? params.unknown_value : c; };
  int top = params.unknown_value;  // the unknown value always counts: it prices the outside
  for (int c = 0; c < 256; ++c) {
    if (count[c]) top = std::max(top, value(c));
  }
  std::array<double, 256> weight{};
  double sum = 0.0;
  for (int c = 0; c < 256; ++c) {
    if (count[c] == 0 && c != kUnknownCost) continue;  // absent values may lie above `top`
    weight[c] = std::exp((value(c) - top) / params.temperature);  // <= 1: no overflow
    sum += weight[c] * count[c];
  }
  CostGrid grid;
  grid.origin = origin;
  grid.resolution = resolution;
  grid.width = width;
  grid.height = height;
  grid.max_cost = static_cast<float>(params.alpha);
  std::array<float, 256> cost{};
  for (int c = 0; c < 256; ++c) {
    cost[c] = static_cast<float>(params.grid_softmax
                                     ? params.alpha * weight[c] / sum
                                     : params.alpha *
                                           std::exp((value(c) - kLethalCost) / params.temperature));
  }
  // Unknown cells outside the grid are not in the sum; never price them above alpha.
  grid.outside_cost = std::min(cost[kUnknownCost], grid.max_cost);
  grid.data.resize(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) grid.data[k] = cost[raw[k]];
  return grid;
}

}  // namespace hip_costmap
