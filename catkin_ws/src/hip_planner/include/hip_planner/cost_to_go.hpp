// Geometry past the 2-s horizon (ours, not the paper's): the geodesic distance to
// the goal through the local costmap's passable cells, and the point a few metres
// along it that the directive region aims at. The paper's directive region points
// straight at the goal, so a wall or a row of trees between the robot and the goal
// leaves every trajectory that ends inside it on the wrong side; aimed along the
// cost-to-go, the region turns around what the costmap has seen. docs/PLANNER.md.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "hip_planner/global_planner.hpp"

namespace hip_planner {

// costmap_2d values C' at and above this (the inscribed radius) put the robot's
// centre in collision; 255 (unknown) is passable.
constexpr std::uint8_t kInscribedCost = 253;

// A blocked_cost (extra metres per metre through a blocked cell) the cost-to-go takes:
// in [0, 1e4], or infinite (never crossed). Its bucket queue is as long as its dearest
// step, so a larger finite one is refused.
inline bool validBlockedCost(double blocked_cost) {
  return blocked_cost >= 0 && (blocked_cost <= 1e4 || std::isinf(blocked_cost));
}

// The cells of a C' grid (row-major, x fastest, cell (0, 0)'s corner at `origin`)
// the robot's centre cannot enter: inscribed or lethal, unknown excluded.
OccupancyGrid lethalCells(const std::vector<std::uint8_t>& raw, int width, int height,
                          const Eigen::Vector2d& origin, double resolution);

// Metres to the goal along 8-connected paths through the free cells of a grid
// that may not hold the goal: Dijkstra from the goal's cell when the grid holds
// it, else from every free border cell, seeded with its straight-line distance to
// the goal (what lies outside the grid is taken as open). With a finite
// `blocked_cost` a blocked cell can be crossed, each metre through it counting as
// 1 + blocked_cost metres: for a costmap that marks what a robot may drive through
// (tall grass in a low height band), a wall of it is a detour, not a dead end.
//
// The search runs only as far as the queries need: a planner asks about cells near
// the robot, and the cells farther from the goal than those are never settled unless
// distances() asks for them all. Each distance is the same to the last bit as that of
// the whole search (the search is the same, stopped between buckets). The queries
// are const but advance the search: one CostToGo is not for concurrent threads.
class CostToGo {
 public:
  CostToGo(const OccupancyGrid& grid, const Eigen::Vector2d& goal,
           double blocked_cost = std::numeric_limits<double>::infinity());

  // Metres from the cell holding `p` (infinite: blocked, cut off, or outside the grid).
  double at(const Eigen::Vector2d& p) const;

  // The point `lookahead` metres from `from` along the steepest descent of the
  // distance (cell centres; the goal itself when it is nearer). When `from` is not
  // on a finite cell the nearest finite cell within 1 m is the start; when there is
  // none, the goal is returned (nothing known says otherwise).
  Eigen::Vector2d aim(const Eigen::Vector2d& from, double lookahead) const;

  const OccupancyGrid& grid() const { return grid_; }
  // Every cell's distance, row-major as the grid (finishes the search).
  const std::vector<float>& distances() const;

 private:
  bool cellOf(const Eigen::Vector2d& p, int& i, int& j) const;  // false also for a non-finite p

  bool passable(int i, int j) const;  // inside, and free or crossable
  bool stepAllowed(int i, int j, int n) const;
  float distanceAt(int i, int j) const;  // final: searches until cell (i, j) is settled
  bool searchBucket() const;             // settles the next bucket; false when none is left

  OccupancyGrid grid_;
  Eigen::Vector2d goal_;
  double blocked_cost_;
  // The search's state (Dijkstra with a bucket queue, cost_to_go.cpp).
  mutable std::vector<float> distance_;
  mutable std::vector<std::uint8_t> settled_;
  mutable std::vector<std::vector<std::uint32_t>> ring_;
  mutable std::uint64_t bucket_ = 0;
  mutable std::size_t next_seed_ = 0, queued_ = 0;
  std::vector<std::pair<float, std::uint32_t>> seeds_;  // sorted
  std::vector<std::uint8_t> open_;  // passable(i, j) at (j + 1) * (width + 2) + i + 1
  float price_[8][3] = {};          // step n's length by how many of its two cells are blocked
  double per_bucket_ = 0;
};

}  // namespace hip_planner
