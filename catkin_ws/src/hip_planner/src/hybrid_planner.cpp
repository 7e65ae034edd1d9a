#include "hip_planner/hybrid_planner.hpp"

#include <algorithm>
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
  if (!(cost_to_go_lookahead >= 0.0) || !std::isfinite(cost_to_go_lookahead)) {
    throw std::invalid_argument("hybrid planner: cost_to_go_lookahead must be >= 0, got " +
                                std::to_string(cost_to_go_lookahead));
  }
  if (!(cost_to_go_weight >= 0.0) || !std::isfinite(cost_to_go_weight)) {
    throw std::invalid_argument("hybrid planner: cost_to_go_weight must be >= 0, got " +
                                std::to_string(cost_to_go_weight));
  }
  if (!(learned_cap > 0.0)) {
    throw std::invalid_argument("hybrid planner: learned_cap must be > 0, got " +
                                std::to_string(learned_cap));
  }
  if (!validBlockedCost(cost_to_go_blocked_cost)) {
    throw std::invalid_argument(
        "hybrid planner: cost_to_go_blocked_cost must be in [0, 1e4] or "
        "infinite, got " +
        std::to_string(cost_to_go_blocked_cost));
  }
  if (!(phi_unfamiliar >= 0.0 && phi_unfamiliar <= 1.0)) {
    throw std::invalid_argument("hybrid planner: phi_unfamiliar must be in [0, 1], got " +
                                std::to_string(phi_unfamiliar));
  }
  if (!(unfamiliarity_low >= 0.0 && unfamiliarity_high > unfamiliarity_low) ||
      !std::isfinite(unfamiliarity_high)) {
    throw std::invalid_argument(
        "hybrid planner: need 0 <= unfamiliarity_low < unfamiliarity_high, got " +
        std::to_string(unfamiliarity_low) + " and " + std::to_string(unfamiliarity_high));
  }
  if (!(cost_to_go_inflation >= 0.0) || !std::isfinite(cost_to_go_inflation)) {
    throw std::invalid_argument("hybrid planner: cost_to_go_inflation must be >= 0 m, got " +
                                std::to_string(cost_to_go_inflation));
  }
  if (!(admissible_quantile >= 0.0 && admissible_quantile <= 1.0)) {
    throw std::invalid_argument("hybrid planner: admissible_quantile must be in [0, 1], got " +
                                std::to_string(admissible_quantile));
  }
  if (!(footprint_length >= 0.0 && footprint_width >= 0.0) || !std::isfinite(footprint_length) ||
      !std::isfinite(footprint_width)) {
    throw std::invalid_argument("hybrid planner: the footprint must be >= 0 m, got " +
                                std::to_string(footprint_length) + " x " +
                                std::to_string(footprint_width));
  }
  directive.validate();
}

double HybridPlannerParams::phiFor(double unfamiliarity) const {
  if (!adaptive_phi || !std::isfinite(unfamiliarity)) return phi;
  const double t = std::clamp(
      (unfamiliarity - unfamiliarity_low) / (unfamiliarity_high - unfamiliarity_low), 0.0, 1.0);
  return phi + t * (phi_unfamiliar - phi);
}

HybridPlanner::HybridPlanner(const HybridPlannerParams& params) : params_(params) {
  params_.validate();
}

Plan HybridPlanner::plan(const TrajectoryLibrary& library, const Pose2D& robot,
                         const Eigen::Vector2d& goal, const CostmapLookup& costmap,
                         const std::optional<std::vector<double>>& log_likelihoods,
                         const CostToGo* cost_to_go, double unfamiliarity,
                         const OccupancyGrid* lethal) const {
  const std::size_t k = library.size();
  const std::size_t h = static_cast<std::size_t>(library.horizon());
  if (log_likelihoods && log_likelihoods->size() != k) {
    throw std::invalid_argument("hybrid planner: " + std::to_string(log_likelihoods->size()) +
                                " log-likelihoods for " + std::to_string(k) + " trajectories");
  }
  Plan plan;
  plan.learner_used = log_likelihoods.has_value();
  plan.unfamiliarity = unfamiliarity;
  plan.phi = plan.learner_used ? params_.phiFor(unfamiliarity) : 1.0;

  std::vector<Trajectory> placed;
  placed.reserve(k);
  for (const Trajectory& t : library.trajectories()) placed.push_back(t.placedAt(robot));
  // Each position's heading: along the path from the robot (kept where it stands still).
  std::vector<Eigen::Vector2d> along(k * h);
  for (std::size_t i = 0; i < k; ++i) {
    double heading = robot.yaw;
    Eigen::Vector2d previous(robot.x, robot.y);
    for (std::size_t j = 0; j < h; ++j) {
      const Eigen::Vector2d& p = placed[i].positions[j];
      if ((p - previous).norm() > 0.01)
        heading = std::atan2(p.y() - previous.y(), p.x() - previous.x());
      previous = p;
      along[i * h + j] = Eigen::Vector2d(std::cos(heading), std::sin(heading));
    }
  }
  // The points each position is looked up at: itself, or its footprint's 3 x 3.
  const bool footprint = params_.footprint_length > 0 || params_.footprint_width > 0;
  const std::size_t per = footprint ? 9 : 1;
  std::vector<Eigen::Vector2d> all;
  all.reserve(k * h * per);
  for (std::size_t n = 0; n < k * h; ++n) {
    const Eigen::Vector2d& p = placed[n / h].positions[n % h];
    if (!footprint) {
      all.push_back(p);
      continue;
    }
    const Eigen::Vector2d across(-along[n].y(), along[n].x());
    for (const double a : {-0.5, 0.0, 0.5}) {
      for (const double b : {-0.5, 0.0, 0.5}) {
        all.push_back(p + a * params_.footprint_length * along[n] +
                      b * params_.footprint_width * across);
      }
    }
  }
  std::vector<float> looked_up;
  costmap(all, looked_up);
  if (looked_up.size() != all.size()) {
    throw std::invalid_argument("hybrid planner: the costmap lookup returned the wrong count");
  }
  std::vector<float> per_position(k * h, 0.f);
  for (std::size_t n = 0; n < per_position.size(); ++n) {
    for (std::size_t s = 0; s < per; ++s)
      per_position[n] = std::max(per_position[n], looked_up[n * per + s]);
  }
  // Positions whose body touches a lethal cell, per trajectory (outside the grid: not
  // lethal). `lethal` is grown by the body's half width, so each disc centre is one lookup.
  std::vector<int> lethal_positions(k, 0);
  if (lethal) {
    const double offset = bodyDiscOffset(params_.footprint_length, params_.footprint_width);
    for (std::size_t n = 0; n < k * h; ++n) {
      const Eigen::Vector2d& p = placed[n / h].positions[n % h];
      for (const double a : {-1.0, 0.0, 1.0}) {
        int ci, cj;
        if (lethal->cellOf(p + a * offset * along[n], ci, cj) && lethal->cell(ci, cj) != 0) {
          ++lethal_positions[n / h];
          break;
        }
      }
    }
  }

  const Eigen::Vector2d here(robot.x, robot.y);
  plan.aim = cost_to_go && params_.cost_to_go_lookahead > 0
                 ? cost_to_go->aim(here, params_.cost_to_go_lookahead)
                 : goal;
  DirectiveCost directive(params_.directive);
  directive.setGoal(here, goal, plan.aim);
  // Metres to go from the robot: the cost-to-go term is the change along a trajectory;
  // an end on a blocked or cut-off cell counts as one that went its own length the
  // wrong way (it cannot be driven to). No finite start: no term.
  const double to_go_here = cost_to_go ? cost_to_go->at(here) : NAN;
  const bool use_to_go = std::isfinite(to_go_here) && params_.cost_to_go_weight > 0;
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
    if (use_to_go) {
      const double to_go_end = cost_to_go->at(placed[i].positions.back());
      c.cost_to_go =
          params_.cost_to_go_weight * (std::isfinite(to_go_end) ? to_go_end - to_go_here : length);
    }
    c.learned = plan.learner_used ? std::min(-(*log_likelihoods)[i], params_.learned_cap) -
                                        params_.length_weight * length
                                  : NAN;
    c.total = c.directive + plan.phi * (c.costmap + c.cost_to_go) +
              (plan.learner_used ? (1 - plan.phi) * c.learned : 0);
  }
  // The rule (admissible_quantile): trajectories through more lethal cells than the least
  // any passes that the learner likes less than the quantile of those least ones are left
  // out. The least is none while a clear trajectory exists. Where phi is 1 (adaptive phi on
  // a scene the learner has not seen, with phi_unfamiliar 1) the learner has no say in the
  // rule either: HIP is then Costmap-only, as it is when the learner is down.
  const int least = k ? *std::min_element(lethal_positions.begin(), lethal_positions.end()) : 0;
  std::vector<double> least_scores;
  for (std::size_t i = 0; i < k; ++i) {
    plan.costs[i].lethal = lethal_positions[i];
    if (lethal_positions[i] == least && plan.learner_used)
      least_scores.push_back((*log_likelihoods)[i]);
  }
  plan.clear = least == 0;
  plan.least_lethal = least;
  if (params_.admissible_quantile > 0 && lethal && plan.learner_used && plan.phi < 1.0 &&
      !least_scores.empty()) {
    const std::size_t q = static_cast<std::size_t>(
        std::floor(params_.admissible_quantile * static_cast<double>(least_scores.size() - 1)));
    std::nth_element(least_scores.begin(), least_scores.begin() + q, least_scores.end());
    const double reference = plan.reference = least_scores[q];
    for (std::size_t i = 0; i < k; ++i) {
      plan.costs[i].admissible = lethal_positions[i] == least || (*log_likelihoods)[i] >= reference;
    }
  }
  plan.admissible = static_cast<std::size_t>(std::count_if(
      plan.costs.begin(), plan.costs.end(), [](const TrajectoryCost& c) { return c.admissible; }));
  auto better = [&](std::size_t i, std::size_t j) {
    if (plan.costs[i].admissible != plan.costs[j].admissible) return plan.costs[i].admissible;
    const double a = plan.costs[i].total, b = plan.costs[j].total;
    return a < b || (a == b && (placed[i].positions.back() - goal).norm() <
                                   (placed[j].positions.back() - goal).norm());
  };
  std::size_t best = 0;
  for (std::size_t i = 1; i < k; ++i) {
    if (better(i, best)) best = i;
  }
  plan.index = best;
  plan.trajectory = placed[best];
  return plan;
}

}  // namespace hip_planner
