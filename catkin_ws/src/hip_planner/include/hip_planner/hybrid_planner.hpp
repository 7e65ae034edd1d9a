// The hybrid imitative planner's criterion (paper eq. 1) over the library:
//   L(tau) = C_directive(tau) + (1 - phi) * (-log q(tau | o) - w |tau|) + phi * sum_i
//   C_costmap(tau_i)
// and its argmin. Costmap-only is phi = 1, Learner-only phi = 0. |tau| is the
// trajectory's length and w = length_weight (ours; 0 is the paper's eq. 1).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "hip_planner/directive_cost.hpp"
#include "hip_planner/trajectory_library.hpp"

namespace hip_planner {

struct HybridPlannerParams {
  double phi = 0.75;  // paper's phi*
  // nats per metre of trajectory length added to log q (ours; 0: the paper's). The
  // density prefers slow futures among equally safe ones (a slow future is a
  // denser one; bench-learner-quality's logq_per_metre_free measures by how much):
  // this undoes that preference for the Learner and HIP alike, inside the learned
  // term, so it keeps that term's weight (1 - phi). Issue 13 item 5, docs/PLANNER.md.
  double length_weight = 0.0;
  DirectiveCostParams directive;
  void validate() const;  // throws std::invalid_argument naming the field
};

// Every term of one trajectory (kept for logging and visualisation).
struct TrajectoryCost {
  // learned: -log q - length_weight * length, as it enters the total
  double directive = 0, learned = 0, costmap = 0, total = 0;
};

struct Plan {
  std::size_t index = 0;              // argmin in the library
  Trajectory trajectory;              // the chosen one, placed in the world
  std::vector<TrajectoryCost> costs;  // per library trajectory
  bool learner_used = false;          // false: no log-likelihoods, planned on the costmap alone
  double phi = 0;                     // the phi actually applied
};

// Costmap cost of world positions (hip_costmap's batched lookup, or any stand-in).
using CostmapLookup = std::function<void(const std::vector<Eigen::Vector2d>&, std::vector<float>&)>;

class HybridPlanner {
 public:
  explicit HybridPlanner(const HybridPlannerParams& params = {});

  // Scores the library placed at `robot` for `goal`. `log_likelihoods` (one per
  // trajectory, already clamped at eta) may be absent: then the learner's term is
  // dropped and phi is taken as 1 (costmap-only), as when the learner is down.
  // Ties of the total go to the trajectory whose end is nearest the goal, then to
  // the lowest index, so the choice is deterministic.
  Plan plan(const TrajectoryLibrary& library, const Pose2D& robot, const Eigen::Vector2d& goal,
            const CostmapLookup& costmap,
            const std::optional<std::vector<double>>& log_likelihoods) const;

  const HybridPlannerParams& params() const { return params_; }

 private:
  HybridPlannerParams params_;
};

}  // namespace hip_planner
