// The Oracle's global planner: A* on a coarse global obstacle grid built from the
// world's rigid objects (unaware of slopes, as in the paper), 8-connected, with
// the robot's radius added to the obstacles.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hip_grid/grid.hpp"

namespace hip_planner {

// data: nonzero where an obstacle is.
struct OccupancyGrid : hip_grid::Grid<std::uint8_t> {
  OccupancyGrid() { resolution = 0.25; }  // m: the Oracle's map (~global_map_resolution)

  // Outside the grid counts as blocked: no path leaves it.
  bool isBlocked(int i, int j) const { return !inside(i, j) || cell(i, j) != 0; }
};

// Grows the obstacles by `radius` metres (a disc), so that a path through free
// cells keeps the robot's centre that far from every obstacle.
OccupancyGrid inflateObstacles(const OccupancyGrid& grid, double radius);

// The shortest 8-connected path from start to goal through free cells, as cell
// centres from start to goal; empty when the goal cannot be reached. A start or
// goal inside an obstacle is moved to the nearest free cell within 1 m.
std::vector<Eigen::Vector2d> planPath(const OccupancyGrid& grid, const Eigen::Vector2d& start,
                                      const Eigen::Vector2d& goal);

// True when the straight segment from a to b crosses only free cells (sampled at a
// quarter cell).
bool segmentFree(const OccupancyGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

// The path with every waypoint dropped that the robot can skip on a free straight
// segment (greedy line of sight from each kept waypoint): A*'s 8-connected
// staircase becomes a few straight legs, which the PID follows without zigzag.
std::vector<Eigen::Vector2d> shortcutPath(const OccupancyGrid& grid,
                                          const std::vector<Eigen::Vector2d>& path);

}  // namespace hip_planner
