// costmap_2d-style inflation of an obstacle grid (ros-planning/navigation,
// inflation_layer): lethal at the obstacle, inscribed within the robot's
// inscribed radius, then an exponential decay out to the inflation radius.
#pragma once

#include <cstdint>
#include <vector>

namespace hip_costmap {

// The costmap_2d cost values C' (0..254) and the unknown marker.
constexpr std::uint8_t kFreeCost = 0;
constexpr std::uint8_t kInscribedCost = 253;
constexpr std::uint8_t kLethalCost = 254;
constexpr std::uint8_t kUnknownCost = 255;

struct InflationParams {
  double inscribed_radius = 0.33;   // m, the Husky footprint's half width
  double inflation_radius = 0.55;   // m, costmap_2d default
  double cost_scaling_factor = 10;  // 1/m, w in 252*exp(-w*(d - r_inscribed))

  // Throws std::invalid_argument naming the field when a value is impossible.
  void validate() const;
};

// Cost of a cell at `distance` metres from the nearest obstacle cell.
std::uint8_t inflationCost(double distance, const InflationParams& params);

// A row-major width x height grid of costmap_2d values at `resolution` m/cell,
// x fastest. Input cells are kLethalCost (obstacle), kUnknownCost or anything
// else (free). Returns the inflated grid: each cell takes the maximum of its
// own value and inflationCost() of its distance to every obstacle; as in
// costmap_2d (inflate_unknown false) an unknown cell stays unknown unless it
// is within the inscribed radius of an obstacle.
std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& grid, int width, int height,
                                  double resolution, const InflationParams& params);

}  // namespace hip_costmap
