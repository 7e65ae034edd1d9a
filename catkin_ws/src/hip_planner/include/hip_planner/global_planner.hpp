// The Oracle's global planner: A* on a coarse global obstacle grid built from the
// world's rigid objects (unaware of slopes, as in the paper), 8-connected, with
// the robot's radius added to the obstacles.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hip_planner {

struct OccupancyGrid {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // corner of cell (0, 0)
  double resolution = 0.25;                          // m per cell
  int width = 0, height = 0;
  std::vector<std::uint8_t> blocked;  // row-major, x fastest; nonzero: obstacle

  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < width && j < height; }
  bool isBlocked(int i, int j) const { return !inside(i, j) || blocked[j * width + i] != 0; }
  // The cell (i, j) holding p (which may lie outside the grid: check inside()).
  void cellOf(const Eigen::Vector2d& p, int& i, int& j) const {
    i = static_cast<int>(std::floor((p.x() - origin.x()) / resolution));
    j = static_cast<int>(std::floor((p.y() - origin.y()) / resolution));
  }
};

// Moves (i, j) to the nearest cell within `radius` metres for which `wanted(i, j)`
// holds (itself if it does); false, and (i, j) unchanged, when there is none.
template <typename Wanted>
bool nearestCell(const OccupancyGrid& g, int& i, int& j, double radius, Wanted wanted) {
  if (wanted(i, j)) return true;
  const int r = static_cast<int>(std::ceil(radius / g.resolution));
  double best = std::numeric_limits<double>::infinity();
  int bi = i, bj = j;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) {
      if (std::hypot(di, dj) < best && wanted(i + di, j + dj)) {
        best = std::hypot(di, dj);
        bi = i + di;
        bj = j + dj;
      }
    }
  }
  if (!std::isfinite(best)) return false;
  i = bi;
  j = bj;
  return true;
}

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
