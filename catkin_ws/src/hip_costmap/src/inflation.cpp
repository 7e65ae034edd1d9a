#include "hip_costmap/inflation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "hip_grid/stamp.hpp"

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
  // Euclidean distances, O(obstacles * kernel) work. Offsets whose cost is free
  // are left out of the kernel: neither combination below changes a cell for them.
  const int r = static_cast<int>(std::floor(params.inflation_radius / resolution));
  std::vector<std::uint8_t> inflated(grid.size(), kFreeCost);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    inflated[i] = grid[i] == kUnknownCost ? kUnknownCost : kFreeCost;
  }
  hip_grid::stampDisc(
      width, height, resolution, r, [&grid](std::size_t k) { return grid[k] == kLethalCost; },
      [&params](double distance) -> std::optional<std::uint8_t> {
        const std::uint8_t cost = inflationCost(distance, params);
        if (cost == kFreeCost) return std::nullopt;
        return cost;
      },
      [&inflated](std::size_t k, std::uint8_t cost) {
        std::uint8_t& cell = inflated[k];
        if (cell == kUnknownCost) {
          if (cost >= kInscribedCost) cell = cost;
        } else {
          cell = std::max(cell, cost);
        }
      });
  return inflated;
}

}  // namespace hip_costmap
