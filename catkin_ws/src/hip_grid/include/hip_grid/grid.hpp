// The one 2D grid of HIP: width x height square cells over the ground plane,
// row-major with x fastest, and the one cell <-> position arithmetic every grid
// (the simulator's obstacle map, the costmap's cost grid, the planner's occupancy
// grid) shares, so that a position falls in the same cell wherever it is looked up.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace hip_grid {

template <typename T>
struct Grid {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // corner of cell (0, 0)
  double resolution = 0.1;                           // m per cell
  int width = 0, height = 0;
  std::vector<T> data;  // row-major, x fastest: cell (i, j) is data[index(i, j)]

  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < width && j < height; }
  // The number of cells, what data holds once filled.
  std::size_t cells() const { return static_cast<std::size_t>(width) * height; }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * width + i; }
  // The cell of data[k]: index's inverse.
  void cellOfIndex(std::size_t k, int& i, int& j) const {
    i = static_cast<int>(k % width);
    j = static_cast<int>(k / width);
  }
  // The cell (i, j) holding p, set also when p lies outside the grid (floor, so
  // that the cells left of and below the grid are negative); false there.
  bool cellOf(const Eigen::Vector2d& p, int& i, int& j) const {
    i = static_cast<int>(std::floor((p.x() - origin.x()) / resolution));
    j = static_cast<int>(std::floor((p.y() - origin.y()) / resolution));
    return inside(i, j);
  }
  Eigen::Vector2d cellCenter(int i, int j) const {
    return origin + resolution * Eigen::Vector2d(i + 0.5, j + 0.5);
  }
  const T& cell(int i, int j) const { return data[index(i, j)]; }
  T& cell(int i, int j) { return data[index(i, j)]; }
};

// Moves (i, j) to the nearest cell within `radius` metres for which `wanted(i, j)`
// holds (itself if it does); false, and (i, j) unchanged, when there is none.
// Ties go to the first in row order (dj, then di, from -r).
template <typename G, typename Wanted>
bool nearestCell(const G& g, int& i, int& j, double radius, Wanted wanted) {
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

}  // namespace hip_grid
