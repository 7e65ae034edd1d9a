#include <gtest/gtest.h>

#include <cmath>

#include "hip_planner/hybrid_planner.hpp"

using namespace hip_planner;

namespace {

// Three straight 2 m trajectories: ahead, 30 degrees left, 30 degrees right.
TrajectoryLibrary fan() {
  std::vector<Trajectory> ts;
  for (double angle : {0.0, M_PI / 6, -M_PI / 6}) {
    Trajectory t;
    for (int h = 1; h <= 10; ++h)
      t.positions.emplace_back(0.2 * h * std::cos(angle), 0.2 * h * std::sin(angle));
    ts.push_back(t);
  }
  return TrajectoryLibrary(ts);
}

// A costmap with cost 1 per position where y > 0.3 (something on the left).
void leftIsCostly(const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
  out.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[i] = p[i].y() > 0.3 ? 1.f : 0.f;
}
void nothingThere(const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
  out.assign(p.size(), 0.f);
}

}  // namespace

TEST(HybridPlanner, CombinesTheTermsWithPhi) {
  HybridPlannerParams params;
  params.phi = 0.75;
  params.directive.width = 10.0;  // every end inside the goal region: no directive cost
  const HybridPlanner planner(params);
  const std::vector<double> log_q{-10.0, 20.0, 0.0};  // the learner likes the left one
  const Plan plan = planner.plan(fan(), {0, 0, 0}, {20, 0}, leftIsCostly, log_q);
  ASSERT_EQ(plan.costs.size(), 3u);
  // left: positions h = 4..10 have y = 0.4..1.0 > 0.3: 7 of them
  EXPECT_DOUBLE_EQ(plan.costs[1].costmap, 7.0);
  EXPECT_DOUBLE_EQ(plan.costs[1].learned, -20.0);
  EXPECT_DOUBLE_EQ(plan.costs[1].total, 0.75 * 7.0 + 0.25 * -20.0);  // 0.25
  EXPECT_DOUBLE_EQ(plan.costs[0].total, 0.25 * 10.0);                // 2.5
  EXPECT_DOUBLE_EQ(plan.costs[2].total, 0.0);
  EXPECT_EQ(plan.index, 2u);  // right: nothing against it
  EXPECT_TRUE(plan.learner_used);
  // Learner only (phi = 0): the left one, which the learner likes best.
  params.phi = 0.0;
  EXPECT_EQ(HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, leftIsCostly, log_q).index, 1u);
}

TEST(HybridPlanner, DirectiveCostSteersTowardsTheGoal) {
  HybridPlannerParams params;  // directive: 2 m wide, delta 64
  const HybridPlanner planner(params);
  const Plan plan =
      planner.plan(fan(), {0, 0, 0}, {0, 20}, nothingThere, std::nullopt);  // goal on the left
  EXPECT_EQ(plan.index, 1u);
  // All three end outside the region (30 degrees left is still outside +-1 m): each
  // pays delta, plus 16 per metre from the region, so the left one, nearest it, wins.
  for (const TrajectoryCost& c : plan.costs) EXPECT_GE(c.directive, 64.0);
  EXPECT_LT(plan.costs[1].directive, plan.costs[0].directive);
  EXPECT_LT(plan.costs[0].directive, plan.costs[2].directive);
}

TEST(HybridPlanner, WithoutTheLearnerItPlansOnTheCostmapAlone) {
  const HybridPlanner planner;
  const Plan plan = planner.plan(fan(), {0, 0, 0}, {20, 0}, leftIsCostly, std::nullopt);
  EXPECT_FALSE(plan.learner_used);
  EXPECT_DOUBLE_EQ(plan.phi, 1.0);
  EXPECT_TRUE(std::isnan(plan.costs[0].learned));
  EXPECT_DOUBLE_EQ(plan.costs[1].total, 7.0);  // its end (1.73, 1.0) is just inside the rectangle
  EXPECT_EQ(plan.index, 0u);  // ahead and right tie at 0: ahead ends nearer the goal
}

TEST(HybridPlanner, TiesGoToTheEndNearestTheGoalThenTheLowestIndex) {
  HybridPlannerParams params;
  params.directive.width = 10.0;
  const HybridPlanner planner(params);
  const std::vector<double> same{0.0, 0.0, 0.0};
  EXPECT_EQ(planner.plan(fan(), {0, 0, 0}, {10, -3}, nothingThere, same).index,
            2u);  // right is nearer
  EXPECT_EQ(planner.plan(fan(), {0, 0, 0}, {10, 3}, nothingThere, same).index, 1u);
  // Mirror-symmetric goal for left and right, ahead nearest: ahead.
  EXPECT_EQ(planner.plan(fan(), {0, 0, 0}, {10, 0}, nothingThere, same).index, 0u);
}

TEST(HybridPlanner, PlacesTheLibraryAtTheRobot) {
  HybridPlannerParams params;
  params.directive.width = 10.0;
  const HybridPlanner planner(params);
  const Plan plan =
      planner.plan(fan(), {5, 5, M_PI / 2}, {5, 25}, nothingThere, std::vector<double>{1, 0, 0});
  EXPECT_EQ(plan.index, 0u);
  EXPECT_NEAR(plan.trajectory.positions.back().x(), 5.0, 1e-12);
  EXPECT_NEAR(plan.trajectory.positions.back().y(), 7.0, 1e-12);
}

TEST(HybridPlanner, TheLengthWeightUndoesTheLearnersPreferenceForSlowFutures) {
  // Two straight trajectories ahead: 1 m and 2 m long (0.5 and 1 m/s). The learner
  // likes the slow one by 3 nats; the costmap sees nothing.
  std::vector<Trajectory> ts(2);
  for (int h = 1; h <= 10; ++h) {
    ts[0].positions.emplace_back(0.1 * h, 0.0);
    ts[1].positions.emplace_back(0.2 * h, 0.0);
  }
  const TrajectoryLibrary library(ts);
  const std::vector<double> log_q{3.0, 0.0};
  HybridPlannerParams params;
  params.directive.width = 10.0;
  params.directive.length = 10.0;  // both end inside the region
  params.phi = 0.0;
  EXPECT_EQ(HybridPlanner(params).plan(library, {0, 0, 0}, {20, 0}, nothingThere, log_q).index, 0u);
  params.length_weight = 4.0;  // 4 nats per metre: the 1 m longer one wins by 1
  const Plan fast = HybridPlanner(params).plan(library, {0, 0, 0}, {20, 0}, nothingThere, log_q);
  EXPECT_EQ(fast.index, 1u);
  EXPECT_NEAR(fast.costs[0].learned, -3.0 - 4.0 * 1.0, 1e-9);
  EXPECT_NEAR(fast.costs[1].learned, 0.0 - 4.0 * 2.0, 1e-9);
  // It is part of the learned term: scaled by 1 - phi, and gone without the learner.
  params.phi = 0.75;
  const Plan hip = HybridPlanner(params).plan(library, {0, 0, 0}, {20, 0}, nothingThere, log_q);
  EXPECT_NEAR(hip.costs[1].total - hip.costs[0].total, 0.25 * (-8.0 + 7.0), 1e-9);
  const Plan alone = HybridPlanner(params).plan(library, {0, 0, 0}, {20, 0}, nothingThere, {});
  EXPECT_TRUE(std::isnan(alone.costs[1].learned));
  params.length_weight = -1.0;
  EXPECT_THROW(HybridPlanner{params}, std::invalid_argument);
}

TEST(HybridPlanner, RejectsBadInput) {
  HybridPlannerParams params;
  params.phi = 1.5;
  EXPECT_THROW(HybridPlanner{params}, std::invalid_argument);
  const HybridPlanner planner;
  EXPECT_THROW(planner.plan(fan(), {0, 0, 0}, {1, 0}, nothingThere, std::vector<double>{1.0}),
               std::invalid_argument);
}

TEST(HybridPlanner, AdaptivePhiRisesWithTheLearnersUnfamiliarity) {
  HybridPlannerParams params;
  params.phi = 0.5;
  params.phi_unfamiliar = 0.9;
  params.unfamiliarity_low = 1.0;
  params.unfamiliarity_high = 2.0;
  EXPECT_DOUBLE_EQ(params.phiFor(3.0), 0.5);  // off: the fixed phi
  params.adaptive_phi = true;
  EXPECT_DOUBLE_EQ(params.phiFor(0.4), 0.5);
  EXPECT_DOUBLE_EQ(params.phiFor(1.5), 0.7);
  EXPECT_DOUBLE_EQ(params.phiFor(7.0), 0.9);
  EXPECT_DOUBLE_EQ(params.phiFor(NAN), 0.5);  // not measured
  // The plan applies it: the learner likes the left trajectory, the costmap dislikes it;
  // familiar, the learner wins, unfamiliar the costmap does.
  params.directive.width = 10.0;
  const HybridPlanner planner(params);
  const std::vector<double> log_q{0.0, 10.0, -5.0};
  const Plan familiar = planner.plan(fan(), {0, 0, 0}, {20, 0}, leftIsCostly, log_q, nullptr, 0.5);
  const Plan novel = planner.plan(fan(), {0, 0, 0}, {20, 0}, leftIsCostly, log_q, nullptr, 5.0);
  EXPECT_DOUBLE_EQ(familiar.phi, 0.5);
  EXPECT_DOUBLE_EQ(novel.phi, 0.9);
  EXPECT_DOUBLE_EQ(novel.unfamiliarity, 5.0);
  EXPECT_EQ(familiar.index, 1u);
  EXPECT_EQ(novel.index, 0u);
  params.unfamiliarity_high = 1.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

TEST(HybridPlanner, AFootprintFeelsARockBesideThePathThatAPointMisses) {
  // Something 0.3-0.5 m left of the straight-ahead path, along it.
  const auto rockOnTheLeft = [](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
    out.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      out[i] = p[i].x() > 0.5 && p[i].y() > 0.3 && p[i].y() < 0.5 ? 6.4f : 0.f;
    }
  };
  HybridPlannerParams params;
  params.directive.width = 10.0;
  const Plan point =
      HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, rockOnTheLeft, std::nullopt);
  EXPECT_DOUBLE_EQ(point.costs[0].costmap, 0.0);
  params.footprint_length = 0.99;  // the Husky
  params.footprint_width = 0.67;
  const Plan husky =
      HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, rockOnTheLeft, std::nullopt);
  EXPECT_GT(husky.costs[0].costmap, 6.4 * 5);  // its left side brushes it most of the way
  EXPECT_EQ(husky.index, 2u);                  // right, away from it
  params.footprint_width = -1.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

TEST(HybridPlanner, ALearnedCapLetsTheCostmapOverruleAVeryUnlikelyVerdict) {
  // The learner finds the right trajectory absurd (-log q 400), the left one likely; the
  // costmap prices the left one's 7 costly positions at 6.4 each.
  const auto costly = [](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
    out.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = p[i].y() > 0.3 ? 6.4f : 0.f;
  };
  HybridPlannerParams params;
  params.phi = 0.5;
  params.directive.width = 10.0;
  const std::vector<double> log_q{-400.0, 10.0, -400.0};
  EXPECT_EQ(HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, costly, log_q).index, 1u);
  params.learned_cap = 64.0;
  const Plan capped = HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, costly, log_q);
  EXPECT_DOUBLE_EQ(capped.costs[0].learned, 64.0);
  // 0.5 x 64 = 32 against 0.5 x (7 x 6.4 - 10) = 17.4: still the left one ...
  EXPECT_EQ(capped.index, 1u);
  // ... but not with a costlier left (every position costly).
  const auto all_left = [](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
    out.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = p[i].y() > 0.05 ? 12.8f : 0.f;
  };
  EXPECT_NE(HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, all_left, log_q).index, 1u);
  params.learned_cap = 0.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

namespace {

// Lethal cells (0.1 m) on a 6 x 6 m grid around the robot: a bush 1.2-1.6 m ahead
// across y in [-0.2, 0.2] (in the straight trajectory's way).
OccupancyGrid bushAhead() {
  OccupancyGrid g;
  g.resolution = 0.1;
  g.origin = Eigen::Vector2d(-3, -3);
  g.width = g.height = 60;
  g.data.assign(60 * 60, 0);
  for (int j = 0; j < 60; ++j) {
    for (int i = 0; i < 60; ++i) {
      const Eigen::Vector2d c = g.cellCenter(i, j);
      if (c.x() > 1.2 && c.x() < 1.6 && std::abs(c.y()) < 0.2) g.cell(i, j) = 1;
    }
  }
  return g;
}

// What the lethal cells cost in the grid: 6.4 on them, 0 elsewhere.
CostmapLookup costOf(const OccupancyGrid& g) {
  return [&g](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
    out.resize(p.size());
    for (std::size_t n = 0; n < p.size(); ++n) {
      int i, j;
      out[n] = g.cellOf(p[n], i, j) && g.cell(i, j) ? 6.4f : 0.f;
    }
  };
}

}  // namespace

TEST(HybridPlanner, DirectionNeverBuysACollisionBothTermsSee) {
  // The goal straight ahead, a region 2 m wide: the straight trajectory (through the bush)
  // ends inside it, the two 30-degree ones outside. The learner too finds the straight one
  // unlikely: below both clear ones.
  HybridPlannerParams params;
  params.directive.delta = 16.0;
  params.directive.width = 1.0;  // |y| <= 0.5: the 30-degree ends (y = 1) lie outside
  const OccupancyGrid lethal = bushAhead();
  const std::vector<double> log_q{-30.0, -5.0, -6.0};
  const Plan before = HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, costOf(lethal), log_q,
                                                 nullptr, NAN, &lethal);
  EXPECT_EQ(before.index, 0u);  // the rule off (the paper's): the region's pull wins
  EXPECT_GT(before.costs[0].lethal, 0);
  EXPECT_EQ(before.costs[1].lethal, 0);
  EXPECT_EQ(before.admissible, 3u);
  params.admissible_quantile = 0.5;
  const Plan after = HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, costOf(lethal), log_q,
                                                nullptr, NAN, &lethal);
  EXPECT_FALSE(after.costs[0].admissible);
  EXPECT_EQ(after.admissible, 2u);
  EXPECT_EQ(after.index, 1u);  // the likelier clear one
  EXPECT_TRUE(after.clear);
}

TEST(HybridPlanner, LethalCellsTheLearnerFindsPassableStayAdmissible) {
  // Tall grass is lethal in the LiDAR grid; the learner, which has driven through it,
  // likes the straight trajectory through it as well as the clear ones: it stays
  // admissible, and the region's pull still chooses it.
  HybridPlannerParams params;
  params.directive.delta = 16.0;
  params.directive.width = 1.0;  // |y| <= 0.5: the 30-degree ends (y = 1) lie outside
  params.admissible_quantile = 0.5;
  const OccupancyGrid lethal = bushAhead();
  const std::vector<double> log_q{-5.0, -5.5, -6.0};
  const Plan plan = HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, costOf(lethal), log_q,
                                               nullptr, NAN, &lethal);
  EXPECT_TRUE(plan.costs[0].admissible);
  EXPECT_EQ(plan.index, 0u);
  // Without the learner (costmap only) the rule has no second term: all stay admissible.
  const Plan alone = HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, costOf(lethal),
                                                std::nullopt, nullptr, NAN, &lethal);
  EXPECT_EQ(alone.admissible, 3u);
  // Every trajectory through lethal cells: nothing to compare with, all admissible, and
  // the plan says no trajectory is clear.
  OccupancyGrid everywhere = lethal;
  everywhere.data.assign(everywhere.data.size(), 1);
  const Plan boxed = HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, costOf(everywhere),
                                                log_q, nullptr, NAN, &everywhere);
  EXPECT_FALSE(boxed.clear);
  EXPECT_EQ(boxed.admissible, 3u);
}

TEST(HybridPlanner, AtPhiOneTheLearnerHasNoSayInTheRule) {
  // The scene of DirectionNeverBuysACollisionBothTermsSee, on which the rule leaves the
  // straight trajectory out; but the learner is unfamiliar with it, and the ramp reaches 1
  // there: HIP plans as Costmap-only does, the rule included.
  HybridPlannerParams params;
  params.directive.delta = 16.0;
  params.directive.width = 1.0;
  params.admissible_quantile = 0.5;
  params.adaptive_phi = true;
  params.phi_unfamiliar = 1.0;
  const OccupancyGrid lethal = bushAhead();
  const std::vector<double> log_q{-30.0, -5.0, -6.0};
  const HybridPlanner planner(params);
  const Plan familiar =
      planner.plan(fan(), {0, 0, 0}, {20, 0}, costOf(lethal), log_q, nullptr, 0.5, &lethal);
  EXPECT_FALSE(familiar.costs[0].admissible);
  const Plan unfamiliar =
      planner.plan(fan(), {0, 0, 0}, {20, 0}, costOf(lethal), log_q, nullptr, 2.5, &lethal);
  EXPECT_DOUBLE_EQ(unfamiliar.phi, 1.0);
  EXPECT_EQ(unfamiliar.admissible, 3u);
  const Plan alone =
      planner.plan(fan(), {0, 0, 0}, {20, 0}, costOf(lethal), std::nullopt, nullptr, 2.5, &lethal);
  EXPECT_EQ(unfamiliar.index, alone.index);
  EXPECT_DOUBLE_EQ(unfamiliar.costs[unfamiliar.index].total, alone.costs[alone.index].total);
}

TEST(HybridPlanner, TheBodyDiscsSeeARockBetweenTheFootprintsPoints) {
  // A single 0.1 m lethal cell 0.25 m left of the straight trajectory, at x = 1.0: under
  // the 1.19 x 1.00 m body, between the 3 x 3 points the costmap term reads (across 0 and
  // +-0.5 m).
  HybridPlannerParams params;
  params.footprint_length = 1.19;
  params.footprint_width = 1.0;
  params.admissible_quantile = 0.5;
  OccupancyGrid rock = bushAhead();
  rock.data.assign(rock.data.size(), 0);
  int i, j;
  ASSERT_TRUE(rock.cellOf({1.0, 0.25}, i, j));
  rock.cell(i, j) = 1;
  const OccupancyGrid grown = inflateObstacles(rock, 0.5 * params.footprint_width);
  const std::vector<double> log_q{-9.0, -5.0, -6.0};  // the learner likes it least
  const Plan plan = HybridPlanner(params).plan(fan(), {0, 0, 0}, {20, 0}, costOf(rock), log_q,
                                               nullptr, NAN, &grown);
  EXPECT_EQ(plan.costs[0].costmap, 0.0);  // the points miss it
  EXPECT_GT(plan.costs[0].lethal, 0);     // the discs do not
  EXPECT_FALSE(plan.costs[0].admissible);
  EXPECT_NE(plan.index, 0u);
  EXPECT_TRUE(plan.clear);
}

TEST(HybridPlanner, WithNothingClearTheLeastLethalAreTheReference) {
  // Lethal cells across the whole way at x in [1.2, 1.6] (tall grass, say): every
  // trajectory passes 3 positions there. A bush on the left one adds a fourth, and the
  // goal lies to the left, so only its end is in the directive region.
  HybridPlannerParams params;
  params.directive.delta = 16.0;
  params.directive.width = 1.0;
  OccupancyGrid g = bushAhead();
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const Eigen::Vector2d c = g.cellCenter(i, j);
      g.cell(i, j) = (c.x() > 1.2 && c.x() < 1.6) || (c - Eigen::Vector2d(0.866, 0.5)).norm() < 0.1;
    }
  const std::vector<double> log_q{-6.0, -30.0, -5.0};  // the left one, through the bush, least
  const Eigen::Vector2d goal(20 * std::cos(M_PI / 6), 20 * std::sin(M_PI / 6));
  const Plan off =
      HybridPlanner(params).plan(fan(), {0, 0, 0}, goal, costOf(g), log_q, nullptr, NAN, &g);
  EXPECT_FALSE(off.clear);
  EXPECT_EQ(off.least_lethal, 3);
  EXPECT_EQ(off.costs[1].lethal, 4);
  EXPECT_EQ(off.admissible, 3u);  // the rule off: all
  params.admissible_quantile = 0.5;
  const Plan on =
      HybridPlanner(params).plan(fan(), {0, 0, 0}, goal, costOf(g), log_q, nullptr, NAN, &g);
  EXPECT_FALSE(on.costs[1].admissible);  // more lethal than the least, and less likely
  EXPECT_TRUE(on.costs[0].admissible);
  EXPECT_TRUE(on.costs[2].admissible);
  EXPECT_NE(on.index, 1u);
}
