#include "hip_costmap/inflation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hip_costmap {

void InflationParams::validate() const {
  auto check = [](bool ok, const char* name, double value) {
    if (!ok) {
      throw std::invalid_argument(std::string("inflation: invalid ") + name + " = " +
                                  std::to_string(value));
    }
  };
  check(std::isfinite(inscribed_radius) && inscribed_radius >= 0, "inscribed_radius",
        inscribed_radius);
  check(std::isfinite(inflation_radius) && inflation_radius >= inscribed_radius,
        "inflation_radius (must be >= inscribed_radius)", inflation_radius);
  check(std::isfinite(cost_scaling_factor) && cost_scaling_factor >= 0, "cost_scaling_factor",
        cost_scaling_factor);
}

std::uint8_t inflationCost(double distance, const InflationParams& params) {
  if (distance <= 0.0) return kLethalCost;
  if (distance <= params.inscribed_radius) return kInscribedCost;
  if (distance > params.inflation_radius) return kFreeCost;
  const double factor =
      std::exp(-params.cost_scaling_factor * (distance - params.inscribed_radius));
  return static_cast<std::uint8_t>((kInscribedCost - 1) * factor);
}

std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& grid, int width, int height,
                                  double resolution, const InflationParams& params) {
  params.validate();
  if (width < 0 || height < 0 || grid.size() != static_cast<std::size_t>(width) * height) {
    throw std::invalid_argument("inflate: grid has " + std::to_string(grid.size()) +
                                " cells, expected width*height = " + std::to_string(width) + "*" +
                                std::to_string(height));
  }
  if (!(resolution > 0.0)) {
    throw std::invalid_argument("inflate: resolution must be positive");
  }

  // Stamp a precomputed kernel of costs around every obstacle cell: exact
  // Euclidean distances, O(obstacles * kernel) work.
  const int r = static_cast<int>(std::floor(params.inflation_radius / resolution));
  std::vector<std::uint8_t> kernel((2 * r + 1) * (2 * r + 1));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      kernel[(dy + r) * (2 * r + 1) + (dx + r)] =
          inflationCost(std::hypot(dx, dy) * resolution, params);
    }
  }

  std::vector<std::uint8_t> inflated(grid.size(), kFreeCost);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    inflated[i] = grid[i] == kUnknownCost ? kUnknownCost : kFreeCost;
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (grid[y * width + x] != kLethalCost) continue;
      for (int dy = std::max(-r, -y); dy <= std::min(r, height - 1 - y); ++dy) {
        for (int dx = std::max(-r, -x); dx <= std::min(r, width - 1 - x); ++dx) {
          const std::uint8_t cost = kernel[(dy + r) * (2 * r + 1) + (dx + r)];
          std::uint8_t& cell = inflated[(y + dy) * width + (x + dx)];
          if (cell == kUnknownCost) {
            if (cost >= kInscribedCost) cell = cost;
          } else {
            cell = std::max(cell, cost);
          }
        }
      }
    }
  }
  return inflated;
}

}  // namespace hip_costmap
