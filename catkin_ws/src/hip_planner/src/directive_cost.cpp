#include "hip_planner/directive_cost.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hip_planner/param_checks.hpp"

namespace hip_planner {

void DirectiveCostParams::validate() const {
  const auto positive = [](double value, const char* name) {
    requirePositive("directive cost", name, value);
  };
  positive(width, "width");
  positive(offset, "offset");
  positive(length, "length");
  positive(near_goal_radius, "near_goal_radius");
  requireNonNegative("directive cost", "delta", delta);
  requireNonNegative("directive cost", "distance_weight", distance_weight);
}

DirectiveCost::DirectiveCost(const DirectiveCostParams& params) : params_(params) {
  params_.validate();
}

void DirectiveCost::setGoal(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal,
                            const Eigen::Vector2d& aim) {
  const Eigen::Vector2d to_aim = aim - robot;
  goal_ = goal;
  // At the goal itself any direction will do: keep the previous axis.
  if (to_aim.norm() > 1e-9) axis_ = to_aim / to_aim.norm();
  near_goal_ = (goal - robot).norm() < params_.offset;
  centre_ = near_goal_ ? goal : Eigen::Vector2d(robot + params_.offset * axis_);
}

bool DirectiveCost::inRegion(const Eigen::Vector2d& end) const {
  return distanceToRegion(end) <= 0.0;
}

double DirectiveCost::distanceToRegion(const Eigen::Vector2d& end) const {
  const Eigen::Vector2d d = end - centre_;
  if (near_goal_) return std::max(0.0, d.norm() - params_.near_goal_radius);
  const double along = std::abs(d.dot(axis_)) - 0.5 * params_.length;
  const double across = std::abs(axis_.x() * d.y() - axis_.y() * d.x()) - 0.5 * params_.width;
  return std::hypot(std::max(along, 0.0), std::max(across, 0.0));
}

}  // namespace hip_planner
