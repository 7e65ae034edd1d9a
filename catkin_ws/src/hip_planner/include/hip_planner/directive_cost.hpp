// The directive cost of paper section III ("Implementing directive costs"):
// delta when a trajectory does not end inside a rectangle that points from the
// robot to the goal, a short distance ahead.
#pragma once

#include <Eigen/Core>

namespace hip_planner {

struct DirectiveCostParams {
  double width = 2.0;   // m, across the robot-to-goal axis (paper: 2 m)
  double offset = 3.0;  // m, from the robot to the rectangle's centre along the axis (paper: 3 m)
  // m, along the axis; the paper leaves it open. 3 m spans 1.5..4.5 m ahead: a
  // 2 s trajectory must average 0.75 m/s to end inside. With 4 m (1..5 m) the
  // imitative model's preference for slow futures crept below the trapped
  // heuristic's 0.3 m/s (seen in the demo).
  double length = 3.0;
  double delta = 64.0;  // cost outside the region; the paper leaves it open (eta's scale)
  // m: once the goal is nearer than `offset`, the region is the disc of this radius
  // around the goal (ours; the paper leaves it open). A box around the goal, as we
  // had first (2 x 2 m), let the learner's favourite slow futures orbit the goal
  // 1.2 m out, outside the 1 m goal radius, until "trapped" (6 of 12 development
  // episodes); with the disc and distance_weight the end nearest the goal wins.
  double near_goal_radius = 1.0;
  // Cost per metre an end lies outside the region, on top of delta (ours, not the
  // paper's). It only orders the trajectories that all pay delta, e.g. near the
  // goal when none of the library reaches the shrunken region: the paper's flat
  // delta then leaves the choice to the other terms, which steered our robot to a
  // standstill 2.8 m short of the goal (trapped). Inside-before-outside is unchanged.
  double distance_weight = 16.0;

  // Throws std::invalid_argument naming the field when a value is impossible.
  void validate() const;
};

// The goal rectangle for a robot at `robot` heading for `goal` (both in the
// same world frame). Near the goal (nearer than `offset`) the region becomes the
// disc of near_goal_radius around the goal, so it never lies beyond the goal and
// a plan that does not reach the goal pays delta.
class DirectiveCost {
 public:
  explicit DirectiveCost(const DirectiveCostParams& params = {});

  void setGoal(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal) {
    setGoal(robot, goal, goal);
  }
  // The same with the rectangle pointing from the robot at `aim` instead (a point
  // along the cost-to-go, cost_to_go.hpp); the disc near the goal is unchanged.
  void setGoal(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal,
               const Eigen::Vector2d& aim);
  bool inRegion(const Eigen::Vector2d& end) const;
  // Metres from `end` to the region (0 inside).
  double distanceToRegion(const Eigen::Vector2d& end) const;
  // 0 inside the region, delta + distance_weight * distance outside.
  double operator()(const Eigen::Vector2d& end) const {
    const double d = distanceToRegion(end);
    return d <= 0.0 ? 0.0 : params_.delta + params_.distance_weight * d;
  }

  const Eigen::Vector2d& centre() const { return centre_; }
  const Eigen::Vector2d& axis() const { return axis_; }
  const DirectiveCostParams& params() const { return params_; }

 private:
  DirectiveCostParams params_;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis_ = Eigen::Vector2d::UnitX();  // unit vector robot -> goal
  bool near_goal_ = false;                           // the region is the goal disc
};

}  // namespace hip_planner
