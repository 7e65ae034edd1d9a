#include "hip_planner/global_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace hip_planner {

OccupancyGrid inflateObstacles(const OccupancyGrid& grid, double radius) {
  OccupancyGrid out = grid;
  const int r = static_cast<int>(std::ceil(radius / grid.resolution));
  for (int j = 0; j < grid.height; ++j) {
    for (int i = 0; i < grid.width; ++i) {
      if (!grid.blocked[j * grid.width + i]) continue;
      for (int dj = -r; dj <= r; ++dj) {
        for (int di = -r; di <= r; ++di) {
          if (std::hypot(di, dj) * grid.resolution > radius + 1e-9 ||
              !grid.inside(i + di, j + dj)) {
            continue;
          }
          out.blocked[(j + dj) * grid.width + (i + di)] = 1;
        }
      }
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> planPath(const OccupancyGrid& g, const Eigen::Vector2d& start,
                                      const Eigen::Vector2d& goal) {
  int si, sj, gi, gj;
  g.cellOf(start, si, sj);
  g.cellOf(goal, gi, gj);
  const auto free = [&g](int i, int j) { return !g.isBlocked(i, j); };
  if (!g.inside(si, sj) || !g.inside(gi, gj) || !nearestCell(g, si, sj, 1.0, free) ||
      !nearestCell(g, gi, gj, 1.0, free)) {
    return {};
  }
  const int n = g.width * g.height;
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Entry = std::pair<double, int>;  // (f = g + h, index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const int s = sj * g.width + si, t = gj * g.width + gi;
  auto heuristic = [&](int i, int j) { return std::hypot(i - gi, j - gj); };
  cost[s] = 0;
  open.push({heuristic(si, sj), s});
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (u == t) break;
    const int ui = u % g.width, uj = u / g.width;
    if (f > cost[u] + heuristic(ui, uj) + 1e-9) continue;  // a stale entry
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || g.isBlocked(ui + di, uj + dj)) continue;
        // No corner cutting between two blocked cells.
        if (di && dj && (g.isBlocked(ui + di, uj) || g.isBlocked(ui, uj + dj))) continue;
        const int v = (uj + dj) * g.width + (ui + di);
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
  for (int v = t; v != -1; v = parent[v]) {
    path.push_back(g.origin + g.resolution * Eigen::Vector2d(v % g.width + 0.5, v / g.width + 0.5));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

bool segmentFree(const OccupancyGrid& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * g.resolution))));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / steps);
    const int i = static_cast<int>(std::floor((p.x() - g.origin.x()) / g.resolution));
    const int j = static_cast<int>(std::floor((p.y() - g.origin.y()) / g.resolution));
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
