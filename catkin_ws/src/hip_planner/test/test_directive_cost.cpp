#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hip_planner/directive_cost.hpp"

using Eigen::Vector2d;
using hip_planner::DirectiveCost;
using hip_planner::DirectiveCostParams;

TEST(DirectiveCost, RectangleAlongTheGoalAxis) {
  DirectiveCostParams params;
  params.length = 4.0;  // width 2, offset 3, length 4 -> 1..5 m ahead, +-1 m across
  DirectiveCost cost(params);
  cost.setGoal(Vector2d(0, 0), Vector2d(20, 0));
  EXPECT_EQ(cost(Vector2d(2.0, 0.0)), 0.0);
  EXPECT_EQ(cost(Vector2d(1.0, 0.99)), 0.0);
  EXPECT_EQ(cost(Vector2d(5.0, -1.0)), 0.0);
  // Outside: delta plus 16 per metre to the region.
  EXPECT_NEAR(cost(Vector2d(0.9, 0.0)), 64.0 + 16 * 0.1, 1e-9);    // too short
  EXPECT_NEAR(cost(Vector2d(2.0, 1.01)), 64.0 + 16 * 0.01, 1e-9);  // beside
  EXPECT_NEAR(cost(Vector2d(-2.0, 0.0)), 64.0 + 16 * 3.0, 1e-9);   // behind
  EXPECT_NEAR(cost(Vector2d(5.1, 0.0)), 64.0 + 16 * 0.1, 1e-9);    // beyond
  EXPECT_NEAR(cost(Vector2d(8.0, 5.0)), 64.0 + 16 * 5.0, 1e-9);    // off a corner (3-4-5)
}

TEST(DirectiveCost, WithoutTheDistanceWeightItIsThePapersFlatDelta) {
  DirectiveCostParams params;
  params.distance_weight = 0.0;
  DirectiveCost cost(params);
  cost.setGoal(Vector2d(0, 0), Vector2d(20, 0));
  EXPECT_EQ(cost(Vector2d(-2.0, 0.0)), 64.0);
  EXPECT_EQ(cost(Vector2d(3.0, 0.0)), 0.0);
}

TEST(DirectiveCost, RotatesAndTranslatesWithRobotAndGoal) {
  DirectiveCostParams params;
  params.length = 4.0;
  params.delta = 10.0;
  DirectiveCost cost(params);
  const Vector2d robot(5, 5);
  cost.setGoal(robot, Vector2d(5, -15));  // goal straight down -y
  EXPECT_TRUE(cost.inRegion(Vector2d(5.0, 3.0)));
  EXPECT_TRUE(cost.inRegion(Vector2d(5.9, 1.5)));
  EXPECT_FALSE(cost.inRegion(Vector2d(7.0, 3.0)));
  EXPECT_FALSE(cost.inRegion(Vector2d(5.0, 7.0)));
  EXPECT_NEAR(cost(Vector2d(7.0, 3.0)), 10.0 + 16 * 1.0, 1e-9);
  // A diagonal goal: 2 m along the 45 degree axis is inside, 2 m along +x is not.
  cost.setGoal(Vector2d(0, 0), Vector2d(10, 10));
  EXPECT_TRUE(cost.inRegion(Vector2d(std::sqrt(2.0), std::sqrt(2.0))));
  EXPECT_FALSE(cost.inRegion(Vector2d(2.0, 0.0)));
}

TEST(DirectiveCost, NearTheGoalTheRegionIsTheGoalDisc) {
  DirectiveCost cost;  // near_goal_radius 1
  cost.setGoal(Vector2d(0, 0), Vector2d(2.5, 0));
  EXPECT_NEAR(cost.centre().x(), 2.5, 1e-12);
  EXPECT_TRUE(cost.inRegion(Vector2d(1.6, 0)));    // 0.9 m short of the goal
  EXPECT_TRUE(cost.inRegion(Vector2d(2.5, 0.5)));  // at the goal
  EXPECT_FALSE(cost.inRegion(Vector2d(1.2, 0)));   // dawdling 1.3 m short
  EXPECT_FALSE(cost.inRegion(Vector2d(-0.6, 0)));  // behind the robot
  // Beside the goal, 1.2 m out (where a box let the robot orbit): outside, 0.2 m.
  EXPECT_NEAR(cost.distanceToRegion(Vector2d(2.5, 1.2)), 0.2, 1e-12);
  EXPECT_NEAR(cost.distanceToRegion(Vector2d(1.7, 0.9)), std::hypot(0.8, 0.9) - 1.0, 1e-12);
  cost.setGoal(Vector2d(0, 0), Vector2d(10, 0));  // far again: the full 1.5..4.5 m
  EXPECT_TRUE(cost.inRegion(Vector2d(1.6, 0)));
  EXPECT_FALSE(cost.inRegion(Vector2d(1.2, 0)));  // too slow a plan
}

TEST(DirectiveCost, ImpossibleParametersAreRejectedByName) {
  DirectiveCostParams params;
  params.width = 0.0;
  try {
    DirectiveCost cost(params);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("width"), std::string::npos);
  }
}
