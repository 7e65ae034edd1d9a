// The hybrid imitative planner's criterion (paper eq. 1) over the library:
//   L(tau) = C_directive(tau) + (1 - phi) * (-log q(tau | o) - w |tau|) + phi * sum_i
//   C_costmap(tau_i)
// and its argmin. Costmap-only is phi = 1, Learner-only phi = 0. |tau| is the
// trajectory's length and w = length_weight (ours; 0 is the paper's eq. 1).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "hip_planner/cost_to_go.hpp"
#include "hip_planner/directive_cost.hpp"
#include "hip_planner/trajectory_library.hpp"

namespace hip_planner {

struct HybridPlannerParams {
  double phi = 0.75;  // paper's phi*
  // nats per metre of trajectory length added to log q (ours; 0: the paper's). The
  // density prefers slow futures among equally safe ones (a slow future is a
  // denser one; bench-learner-quality's logq_per_metre_free measures by how much):
  // this undoes that preference for the Learner and HIP alike, inside the learned
  // term, so it keeps that term's weight (1 - phi); docs/PLANNER.md.
  double length_weight = 0.0;
  // nats: -log q above this counts as this (ours; infinite: the paper's). The service
  // clamps log q at eta from above; far below, the density's verdicts on futures unlike
  // any it was trained on (hundreds of nats apart among the trajectories of one
  // replan) swamp a costmap term that is at most alpha x H = eta: capped at eta, "very
  // unlikely" weighs at most as much as "runs through lethal cells all the way".
  double learned_cap = std::numeric_limits<double>::infinity();
  // Geometry past the horizon (ours; cost_to_go.hpp). m along the costmap's
  // cost-to-go that the directive region aims at; 0: at the goal, the paper's form.
  // Used when the planner is given a cost-to-go (Costmap-only and HIP).
  double cost_to_go_lookahead = 0.0;
  // per metre of cost-to-go an end gains or loses against the robot's, inside the
  // geometric term (weighted by phi like the costmap sum); 0: none.
  double cost_to_go_weight = 0.0;
  // extra metres per metre through a cell the robot cannot enter; infinite: a wall
  // (for a costmap that marks only what stops the robot), finite: a price (for one
  // that marks tall grass too).
  double cost_to_go_blocked_cost = std::numeric_limits<double>::infinity();
  // m the lethal cells are grown by for the cost-to-go: where the robot's centre cannot
  // be. 0 for a costmap whose inscribed radius already grows them; the robot's half
  // width for one that leaves the body to the footprint (the body then counts once).
  double cost_to_go_inflation = 0.0;
  // Adaptive phi (ours): with the learner's unfamiliarity u of the scene
  // (hip_learner.familiarity: 1 = its training frames' 95th percentile), phi rises
  // linearly from `phi` at u <= unfamiliarity_low to phi_unfamiliar at u >=
  // unfamiliarity_high: geometry weighs more where the learner has not been.
  bool adaptive_phi = false;
  double phi_unfamiliar = 0.95;
  double unfamiliarity_low = 1.0, unfamiliarity_high = 2.0;
  // The robot's footprint (ours; 0 x 0: a point, the paper's): a trajectory position
  // costs the dearest cell under a length x width rectangle along its heading (3 x 3
  // points: corners, edge midpoints, centre), as ROS's local planners check a
  // footprint; a point misses the Husky's corners brushing a rock beside its path.
  double footprint_length = 0.0, footprint_width = 0.0;  // m
  // Direction never buys a collision (ours; 0: off, the paper's). A trajectory's lethal
  // count is the number of its positions where the body touches a lethal cell of the
  // grid given to plan(): three discs of the footprint's half width along its heading
  // (bodyDiscOffset), which cover it but for a few centimetres at its corners, where the
  // 3 x 3 points of the costmap term leave 0.4-0.6 m between them. A trajectory is
  // inadmissible when both terms judge it colliding: its count exceeds the least in the
  // library (0 while a clear one exists), and the learner scores it below the
  // `admissible_quantile` quantile of the log q it gives the least-lethal ones: not as
  // passable as a typical one of those. Tall grass, lethal in the LiDAR grid but likely
  // to the learner, stays admissible. The argmin is taken over the admissible ones.
  double admissible_quantile = 0.0;
  DirectiveCostParams directive;
  // The phi for unfamiliarity u (NaN: unknown, the fixed phi).
  double phiFor(double unfamiliarity) const;
  void validate() const;  // throws std::invalid_argument naming the field
};

// Every term of one trajectory (kept for logging and visualisation).
struct TrajectoryCost {
  // learned: -log q - length_weight * length, as it enters the total
  // cost_to_go: cost_to_go_weight * (metres to go from the end - from the robot)
  double directive = 0, learned = 0, costmap = 0, cost_to_go = 0, total = 0;
  int lethal = 0;          // footprint samples on lethal cells (0 without a grid)
  bool admissible = true;  // see HybridPlannerParams::admissible_quantile
};

struct Plan {
  std::size_t index = 0;              // argmin in the library
  Trajectory trajectory;              // the chosen one, placed in the world
  std::vector<TrajectoryCost> costs;  // per library trajectory
  bool learner_used = false;          // false: no log-likelihoods, planned on the costmap alone
  double phi = 0;                     // the phi actually applied
  double unfamiliarity = NAN;         // the learner's, as given (NaN: none)
  Eigen::Vector2d aim = Eigen::Vector2d::Zero();  // where the directive region points
  std::size_t admissible = 0;  // trajectories the rule left (all of them when it is off)
  bool clear = true;           // whether some trajectory passes no lethal cell
  int least_lethal = 0;        // the least lethal count of any trajectory (0: clear)
  // The rule's reference log-likelihood (the quantile of the least lethal ones' scores);
  // NaN where the rule did not run (off, no learner, phi 1, no lethal grid).
  double reference = NAN;
};

// m from a position to its outer body discs along the heading: the discs of radius
// width / 2 at 0 and +-offset cover a length x width rectangle but for its corners (each
// 0.06 x width outside) and slivers of its sides between discs (2 cm deep for a 1.19 x
// 1.10 m one, more for longer ones); 0 for a point or one as long as half its width.
inline double bodyDiscOffset(double length, double width) {
  return std::max(0.0, 0.5 * length - 0.25 * width);
}

// Costmap cost of world positions (hip_costmap's batched lookup, or any stand-in).
using CostmapLookup = std::function<void(const std::vector<Eigen::Vector2d>&, std::vector<float>&)>;

class HybridPlanner {
 public:
  explicit HybridPlanner(const HybridPlannerParams& params = {});

  // Scores the library placed at `robot` for `goal`. `log_likelihoods` (one per
  // trajectory, already clamped at eta) may be absent: then the learner's term is
  // dropped and phi is taken as 1 (costmap-only), as when the learner is down.
  // `cost_to_go` (may be null: the paper's planner) turns the directive region
  // towards it and adds its term; `unfamiliarity` sets phi when adaptive_phi; `lethal`
  // (may be null: no rule) holds the grid's lethal cells for admissible_quantile, grown by
  // footprint_width / 2 (inflateObstacles), so that a disc's centre on a blocked cell
  // means the disc touches a lethal one. Ties of the total
  // go to the trajectory whose end is nearest the goal, then to the lowest index, so the choice is
  // deterministic.
  Plan plan(const TrajectoryLibrary& library, const Pose2D& robot, const Eigen::Vector2d& goal,
            const CostmapLookup& costmap, const std::optional<std::vector<double>>& log_likelihoods,
            const CostToGo* cost_to_go = nullptr, double unfamiliarity = NAN,
            const OccupancyGrid* lethal = nullptr) const;

  const HybridPlannerParams& params() const { return params_; }

 private:
  HybridPlannerParams params_;
};

}  // namespace hip_planner
