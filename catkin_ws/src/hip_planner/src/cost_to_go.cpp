#include "hip_planner/cost_to_go.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace hip_planner {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};

}  // namespace

bool CostToGo::passable(int i, int j) const {
  return grid_.inside(i, j) && (std::isfinite(blocked_cost_) || !grid_.isBlocked(i, j));
}

// A diagonal step may not cut the corner of a cell it could not enter.
bool CostToGo::stepAllowed(int i, int j, int n) const {
  if (!passable(i + kDi[n], j + kDj[n])) return false;
  return n < 4 || (passable(i + kDi[n], j) && passable(i, j + kDj[n]));
}

OccupancyGrid lethalCells(const std::vector<std::uint8_t>& raw, int width, int height,
                          const Eigen::Vector2d& origin, double resolution) {
  if (width < 0 || height < 0 ||
      raw.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("lethal cells: " + std::to_string(raw.size()) + " values for " +
                                std::to_string(width) + " x " + std::to_string(height) + " cells");
  }
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("lethal cells: resolution must be > 0");
  }
  OccupancyGrid g;
  g.origin = origin;
  g.resolution = resolution;
  g.width = width;
  g.height = height;
  g.data.resize(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    g.data[k] = raw[k] >= kInscribedCost && raw[k] != 255;
  }
  return g;
}

CostToGo::CostToGo(const OccupancyGrid& grid, const Eigen::Vector2d& goal, double blocked_cost)
    : grid_(grid), goal_(goal), blocked_cost_(blocked_cost) {
  if (!validBlockedCost(blocked_cost_))
    throw std::invalid_argument("cost-to-go: blocked_cost must be in [0, 1e4] or infinite");
  const int w = grid_.width, h = grid_.height;
  distance_.assign(grid_.cells(), kInfinity);
  if (grid_.cells() == 0 || !(grid_.resolution > 0)) return;
  if (grid_.cells() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("cost-to-go: the grid has too many cells");
  open_.assign(static_cast<std::size_t>(w + 2) * (h + 2), 0);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) open_[(j + 1) * (w + 2) + i + 1] = passable(i, j);
  }
  auto seed = [&](int i, int j, float d) {
    if (!passable(i, j)) return;
    const std::size_t k = grid_.index(i, j);
    if (!(d < distance_[k])) return;
    distance_[k] = d;
    seeds_.push_back({d, static_cast<std::uint32_t>(k)});
  };
  int gi, gj;
  if (cellOf(goal_, gi, gj)) {
    seed(gi, gj, 0.f);
  } else {
    for (int i = 0; i < w; ++i) {
      for (int j : {0, h - 1})
        seed(i, j, static_cast<float>((grid_.cellCenter(i, j) - goal_).norm()));
    }
    for (int j = 1; j + 1 < h; ++j) {
      for (int i : {0, w - 1})
        seed(i, j, static_cast<float>((grid_.cellCenter(i, j) - goal_).norm()));
    }
  }
  std::sort(seeds_.begin(), seeds_.end());
  const float r = static_cast<float>(grid_.resolution);
  const float step[8] = {
      r, r, r, r, r * std::sqrt(2.f), r * std::sqrt(2.f), r * std::sqrt(2.f), r * std::sqrt(2.f)};
  // The price of step n by how many of its two cells are blocked (half of the step
  // lies in each cell: a blocked one charges its half).
  for (int n = 0; n < 8; ++n) {
    for (int crossing = 0; crossing < 3; ++crossing) {
      price_[n][crossing] =
          crossing ? step[n] * (1.0f + 0.5f * crossing * static_cast<float>(blocked_cost_))
                   : step[n];
    }
  }
  // Dijkstra with a bucket queue (Dial's): buckets half a cell wide, so that no step
  // (at least a cell long) lands in the bucket it leaves, and every cell of a bucket
  // is final when its bucket comes. The distances are Dijkstra's exactly: each is the
  // least of its seed and of (a neighbour's distance + the step's price), whatever
  // order the cells of one bucket are taken in. The buckets form a ring as long as
  // the dearest step; seeds join when the ring reaches their bucket.
  per_bucket_ = 2.0 / grid_.resolution;
  float dearest = 0.f;
  const int worst = std::isfinite(blocked_cost_) ? 2 : 0;  // (infinite: blocked never entered)
  for (int n = 0; n < 8; ++n) dearest = std::max(dearest, price_[n][worst]);
  ring_.resize(static_cast<std::size_t>(static_cast<double>(dearest) * per_bucket_) + 3);
  settled_.assign(grid_.cells(), 0);
}

bool CostToGo::searchBucket() const {
  if (queued_ == 0 && next_seed_ >= seeds_.size()) return false;
  const auto bucketOf = [this](float d) {
    return static_cast<std::uint64_t>(static_cast<double>(d) * per_bucket_);
  };
  const std::size_t ring_size = ring_.size();
  if (queued_ == 0) bucket_ = std::max(bucket_, bucketOf(seeds_[next_seed_].first));
  for (; next_seed_ < seeds_.size() && bucketOf(seeds_[next_seed_].first) <= bucket_;
       ++next_seed_) {
    ring_[bucket_ % ring_size].push_back(seeds_[next_seed_].second);
    ++queued_;
  }
  const int w = grid_.width, row = w + 2;  // (row: of open_, which has a border)
  std::vector<std::uint32_t>& here = ring_[bucket_ % ring_size];
  for (std::size_t q = 0; q < here.size(); ++q) {  // (grows only into later buckets)
    const std::uint32_t u = here[q];
    --queued_;
    if (settled_[u]) continue;
    settled_[u] = 1;
    const float d = distance_[u];
    const int uj = static_cast<int>(u / w), ui = static_cast<int>(u - uj * w);
    const std::uint8_t* const o = &open_[(uj + 1) * row + ui + 1];
    const bool blocked_u = grid_.data[u] != 0;
    for (int n = 0; n < 8; ++n) {  // stepAllowed(ui, uj, n), on the bordered grid
      if (!o[kDj[n] * row + kDi[n]]) continue;
      if (n >= 4 && !(o[kDi[n]] && o[kDj[n] * row])) continue;
      const std::uint32_t v = u + kDj[n] * w + kDi[n];
      const int crossing = blocked_u + (grid_.data[v] != 0);
      const float reached = d + price_[n][crossing];
      if (reached < distance_[v]) {
        distance_[v] = reached;
        ring_[bucketOf(reached) % ring_size].push_back(v);
        ++queued_;
      }
    }
  }
  here.clear();
  ++bucket_;
  return true;
}

float CostToGo::distanceAt(int i, int j) const {
  if (!passable(i, j)) return kInfinity;  // (never reached: no need to search)
  const std::size_t k = grid_.index(i, j);
  while (!settled_[k] && searchBucket()) {
  }
  return distance_[k];
}

const std::vector<float>& CostToGo::distances() const {
  while (searchBucket()) {
  }
  return distance_;
}

bool CostToGo::cellOf(const Eigen::Vector2d& p, int& i, int& j) const {
  return p.allFinite() && grid_.cellOf(p, i, j);  // (the cast of a NaN is undefined)
}

double CostToGo::at(const Eigen::Vector2d& p) const {
  int i, j;
  if (!cellOf(p, i, j)) return std::numeric_limits<double>::infinity();
  return distanceAt(i, j);
}

Eigen::Vector2d CostToGo::aim(const Eigen::Vector2d& from, double lookahead) const {
  int i, j;
  if (!cellOf(from, i, j)) return goal_;
  // Start on the nearest finite cell within 1 m.
  const auto finite = [&](int ci, int cj) {
    return grid_.inside(ci, cj) && std::isfinite(distanceAt(ci, cj));
  };
  if (!hip_grid::nearestCell(grid_, i, j, 1.0, finite)) return goal_;
  Eigen::Vector2d at = from;
  double left = lookahead;
  while (left > 0) {
    int best = -1;
    float lowest = distanceAt(i, j);
    for (int n = 0; n < 8; ++n) {
      if (!stepAllowed(i, j, n)) continue;
      const float d = distanceAt(i + kDi[n], j + kDj[n]);
      if (d < lowest) {
        lowest = d;
        best = n;
      }
    }
    if (best < 0) {  // the goal's cell, or a border seed: on towards the goal in a line
      const Eigen::Vector2d towards = goal_ - at;
      const double n = towards.norm();
      return n <= left ? goal_ : Eigen::Vector2d(at + towards * (left / n));
    }
    i += kDi[best];
    j += kDj[best];
    const Eigen::Vector2d next = grid_.cellCenter(i, j);
    left -= (next - at).norm();
    at = next;
  }
  return at;
}

}  // namespace hip_planner
