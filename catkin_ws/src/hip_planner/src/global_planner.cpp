#include "hip_planner/global_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

#include "hip_grid/stamp.hpp"

namespace hip_planner {

OccupancyGrid inflateObstacles(const OccupancyGrid& grid, double radius) {
  OccupancyGrid out = grid;
  const int r = static_cast<int>(std::ceil(radius / grid.resolution));
  hip_grid::stampDisc(
      grid.width, grid.height, grid.resolution, r,
      [&grid](std::size_t k) { return grid.data[k] != 0; },
      [radius](double distance) -> std::optional<std::uint8_t> {
        if (distance > radius + 1e-9) return std::nullopt;
        return 1;
      },
      [&out](std::size_t k, std::uint8_t blocked) { out.data[k] = blocked; });
  return out;
}

std::vector<Eigen::Vector2d> planPath(const OccupancyGrid& g, const Eigen::Vector2d& start,
                                      const Eigen::Vector2d& goal) {
  int si, sj, gi, gj;
  const auto free = [&g](int i, int j) { return !g.isBlocked(i, j); };
  if (!g.cellOf(start, si, sj) || !g.cellOf(goal, gi, gj) ||
      !hip_grid::nearestCell(g, si, sj, 1.0, free) ||
      !hip_grid::nearestCell(g, gi, gj, 1.0, free)) {
    return {};
  }
  const std::size_t n = g.cells();
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, kNone);
  using Entry = std::pair<double, std::size_t>;  // (f = g + h, index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const std::size_t s = g.index(si, sj), t = g.index(gi, gj);
  auto heuristic = [&](int i, int j) { return std::hypot(i - gi, j - gj); };
  cost[s] = 0;
  open.push({heuristic(si, sj), s});
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (u == t) break;
    int ui, uj;
    g.cellOfIndex(u, ui, uj);
    if (f > cost[u] + heuristic(ui, uj) + 1e-9) continue;  // a stale entry
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || g.isBlocked(ui + di, uj + dj)) continue;
        // No corner cutting between two blocked cells.
        if (di && dj && (g.isBlocked(ui + di, uj) || g.isBlocked(ui, uj + dj))) continue;
        const std::size_t v = g.index(ui + di, uj + dj);
        const double c = cost[u] + std::hypot(di, dj);
        if (c < cost[v]) {
          cost[v] = c;
          parent[v] = u;
          open.push({c + heuristic(ui + di, uj + dj), v});
        }
      }
    }
  }
  if (!std::isfinite(cost[t])) return {};
  std::vector<Eigen::Vector2d> path;
  for (std::size_t v = t; v != kNone; v = parent[v]) {
    int i, j;
    g.cellOfIndex(v, i, j);
    path.push_back(g.cellCenter(i, j));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

bool segmentFree(const OccupancyGrid& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * g.resolution))));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
    int i, j;
    g.cellOf(p, i, j);
    if (g.isBlocked(i, j)) return false;
  }
  return true;
}

std::vector<Eigen::Vector2d> shortcutPath(const OccupancyGrid& g,
                                          const std::vector<Eigen::Vector2d>& path) {
  if (path.size() < 3) return path;
  std::vector<Eigen::Vector2d> out{path.front()};
  std::size_t from = 0;
  while (from + 1 < path.size()) {
    std::size_t to = from + 1;  // always free: neighbouring cells of the A* path
    while (to + 1 < path.size() && segmentFree(g, path[from], path[to + 1])) ++to;
    out.push_back(path[to]);
    from = to;
  }
  return out;
}

}  // namespace hip_planner
