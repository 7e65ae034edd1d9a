#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hip_planner/methods.hpp"

using namespace hip_planner;

TEST(Methods, NamesRoundTripAndUnknownNamesAreListed) {
  for (const char* name : {"hip", "costmap", "learner", "straight", "random", "bc", "oracle"}) {
    EXPECT_STREQ(toString(parseMethod(name)), name);
  }
  try {
    parseMethod("hybrid");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not one of hip, costmap"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(phiOf(Method::Hip, 0.75), 0.75);
  EXPECT_DOUBLE_EQ(phiOf(Method::Costmap, 0.75), 1.0);
  EXPECT_DOUBLE_EQ(phiOf(Method::Learner, 0.75), 0.0);
  EXPECT_TRUE(needsLearner(Method::Hip));
  EXPECT_FALSE(needsLearner(Method::Costmap));
}

TEST(Methods, StraightPlanHeadsForTheGoalAndStopsThere) {
  const Trajectory plan = straightPlan({0, 0, 2.0}, {3, 4}, 1.0, 10, 0.2);
  ASSERT_EQ(plan.positions.size(), 10u);
  EXPECT_NEAR(plan.positions[0].x(), 0.12, 1e-12);
  EXPECT_NEAR(plan.positions[0].y(), 0.16, 1e-12);
  const Trajectory near = straightPlan({0, 0, 0}, {0.5, 0}, 1.0, 10, 0.2);
  EXPECT_NEAR(near.positions.back().x(), 0.5, 1e-12);
}

TEST(Methods, PolylinePlanTurnsAtTheWaypointsAtConstantSpeed) {
  // 1 m east, then north; 0.5 m per step.
  const Trajectory plan = polylinePlan({0, 0, 0}, {{0, 0}, {1, 0}, {1, 3}}, 2.5, 10, 0.2);
  ASSERT_EQ(plan.positions.size(), 10u);
  EXPECT_TRUE(plan.positions[0].isApprox(Eigen::Vector2d(0.5, 0)));
  EXPECT_TRUE(plan.positions[1].isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(plan.positions[2].isApprox(Eigen::Vector2d(1, 0.5)));
  EXPECT_TRUE(plan.positions[6].isApprox(Eigen::Vector2d(1, 2.5)));
  for (int h = 7; h < 10; ++h) EXPECT_TRUE(plan.positions[h].isApprox(Eigen::Vector2d(1, 3)));
  // The robot off the path's first point heads for the second waypoint directly.
  const Trajectory off = polylinePlan({0, -1, 0}, {{0, 0}, {0, 3}}, 1.0, 5, 0.2);
  EXPECT_TRUE(off.positions[0].isApprox(Eigen::Vector2d(0, -0.8)));
  // No waypoints beyond the start: stay.
  const Trajectory stay = polylinePlan({2, 2, 0}, {{2, 2}}, 1.0, 3, 0.2);
  for (const auto& p : stay.positions) EXPECT_TRUE(p.isApprox(Eigen::Vector2d(2, 2)));
}

TEST(Methods, RandomDriverIsStickySeededAndUniform) {
  RandomDriver a({0.5, 1.0}, {-1.0, 0.0, 1.0}, 0.5, 2.0, 7),
      b({0.5, 1.0}, {-1.0, 0.0, 1.0}, 0.5, 2.0, 7);
  std::set<std::pair<double, double>> seen;
  int changes = 0;
  Command last = a.command(0.0);
  b.command(0.0);
  for (int k = 1; k < 3000; ++k) {
    const Command c = a.command(0.1 * k), d = b.command(0.1 * k);
    ASSERT_EQ(c.v, d.v);
    ASSERT_EQ(c.w, d.w);
    seen.insert({c.v, c.w});
    changes += (c.v != last.v || c.w != last.w);
    last = c;
  }
  EXPECT_EQ(seen.size(), 6u);  // every action drawn
  // Held 0.5-2 s (mean 1.25 s) over 300 s: about 240 draws, some repeating the last.
  EXPECT_GT(changes, 120);
  EXPECT_LT(changes, 300);
}
