#include "hip_planner/hybrid_planner.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hip_planner {

void HybridPlannerParams::validate() const {
  if (!(phi >= 0.0 && phi <= 1.0)) {
    throw std::invalid_argument("hybrid planner: phi must be in [0, 1], got " +
                                std::to_string(phi));
  }
  if (!(length_weight >= 0.0) || !std::isfinite(length_weight)) {
    throw std::invalid_argument("hybrid planner: length_weight must be >= 0, got " +
                                std::to_string(length_weight));
  }
  directive.validate();
}

HybridPlanner::HybridPlanner(const HybridPlannerParams& params) : params_(params) {
  params_.validate();
}

Plan HybridPlanner::plan(const TrajectoryLibrary& library, const Pose2D& robot,
                         const Eigen::Vector2d& goal, const CostmapLookup& costmap,
                         const std::optional<std::vector<double>>& log_likelihoods) const {
  const std::size_t k = library.size();
  const std::size_t h = static_cast<std::size_t>(library.horizon());
  if (log_likelihoods && log_likelihoods->size() != k) {
    throw std::invalid_argument("hybrid planner: " + std::to_string(log_likelihoods->size()) +
                                " log-likelihoods for " + std::to_string(k) + " trajectories");
  }
  Plan plan;
  plan.learner_used = log_likelihoods.has_value();
  plan.phi = plan.learner_used ? params_.phi : 1.0;

  std::vector<Trajectory> placed;
  placed.reserve(k);
  std::vector<Eigen::Vector2d> all;
  all.reserve(k * h);
  for (const Trajectory& t : library.trajectories()) {
    placed.push_back(t.placedAt(robot));
    all.insert(all.end(), placed.back().positions.begin(), placed.back().positions.end());
  }
  std::vector<float> per_position;
  costmap(all, per_position);
  if (per_position.size() != all.size()) {
    throw std::invalid_argument("hybrid planner: the costmap lookup returned the wrong count");
  }

  DirectiveCost directive(params_.directive);
  directive.setGoal(Eigen::Vector2d(robot.x, robot.y), goal);
  plan.costs.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    TrajectoryCost& c = plan.costs[i];
    c.directive = directive(placed[i].positions.back());
    for (std::size_t j = 0; j < h; ++j) c.costmap += per_position[i * h + j];
    double length = 0;  // of the path from the robot through its positions
    Eigen::Vector2d previous(robot.x, robot.y);
    for (const Eigen::Vector2d& p : placed[i].positions) {
      length += (p - previous).norm();
      previous = p;
    }
    c.learned = plan.learner_used ? -(*log_likelihoods)[i] - params_.length_weight * length : NAN;
    c.total =
        c.directive + plan.phi * c.costmap + (plan.learner_used ? (1 - plan.phi) * c.learned : 0);
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < k; ++i) {
    const double a = plan.costs[i].total, b = plan.costs[best].total;
    if (a < b || (a == b && (placed[i].positions.back() - goal).norm() <
                                (placed[best].positions.back() - goal).norm())) {
      best = i;
    }
  }
  plan.index = best;
  plan.trajectory = placed[best];
  return plan;
}

}  // namespace hip_planner
