#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

#include "hip_planner/cost_to_go.hpp"
#include "hip_planner/hybrid_planner.hpp"

using namespace hip_planner;

namespace {

// A 20 x 20 m grid at 0.1 m around the origin, all free.
OccupancyGrid openField() {
  OccupancyGrid g;
  g.origin = {-10, -10};
  g.resolution = 0.1;
  g.width = g.height = 200;
  g.data.assign(200 * 200, 0);
  return g;
}

// A wall across the x axis at x = 3 m, from y = -4 to 4 m, 0.3 m thick.
OccupancyGrid wallAhead() {
  OccupancyGrid g = openField();
  for (int j = 60; j < 140; ++j) {
    for (int i = 130; i < 133; ++i) g.cell(i, j) = 1;
  }
  return g;
}

}  // namespace

TEST(LethalCells, BlockInscribedAndLethalButNotUnknown) {
  const OccupancyGrid g = lethalCells({0, 252, 253, 254, 255, 100}, 3, 2, {1, 2}, 0.5);
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  EXPECT_EQ(g.origin, Eigen::Vector2d(1, 2));
  EXPECT_EQ(g.data, (std::vector<std::uint8_t>{0, 0, 1, 1, 0, 0}));
  EXPECT_THROW(lethalCells({0, 1, 2}, 2, 2, {0, 0}, 0.5), std::invalid_argument);
  EXPECT_THROW(lethalCells({0}, 1, 1, {0, 0}, 0.0), std::invalid_argument);
}

TEST(CostToGo, IsTheStraightLineDistanceInTheOpen) {
  const CostToGo c(openField(), {5, 0});
  EXPECT_NEAR(c.at({-5, 0}), 10.0, 0.1);
  // 8-connected paths are at most ~8 % longer than the straight line.
  const double d = c.at({-5, 6});
  EXPECT_GE(d, std::hypot(10, 6) - 0.2);
  EXPECT_LE(d, 1.09 * std::hypot(10, 6));
  EXPECT_TRUE(c.aim({-5, 0}, 3).isApprox(Eigen::Vector2d(-2, 0), 0.05));
}

TEST(CostToGo, GoesAroundAWallAndAimsPastItsEnd) {
  const CostToGo c(wallAhead(), {6, 0});
  EXPECT_FALSE(std::isfinite(c.at({3.05, 0})));  // on the wall
  // From the origin the way round either end of the wall: > 2 * hypot(3, 4).
  EXPECT_GT(c.at({0, 0}), 2 * std::hypot(3.0, 4.0) - 0.2);
  const Eigen::Vector2d aim = c.aim({0, 0}, 3);
  EXPECT_GT(std::abs(aim.y()), 1.5) << "aim " << aim.transpose();  // towards an end of the wall
  EXPECT_LT(aim.x(), 3.0);
}

TEST(CostToGo, APricedBlockedCellIsADetourNotADeadEnd) {
  // The wall now runs across the whole grid: no way round it.
  OccupancyGrid g = openField();
  for (int j = 0; j < g.height; ++j) {
    for (int i = 130; i < 133; ++i) g.cell(i, j) = 1;
  }
  EXPECT_FALSE(std::isfinite(CostToGo(g, {6, 0}).at({0, 0})));
  // Crossing its 0.3 m at 1 + 4 m a metre: 6 m of open ground plus 4 x 0.3 m.
  const CostToGo priced(g, {6, 0}, 4.0);
  EXPECT_NEAR(priced.at({0, 0}), 6.0 + 4.0 * 0.3, 0.15);
  EXPECT_TRUE(std::isfinite(priced.at({3.05, 0})));
  EXPECT_NEAR(priced.aim({0, 0}, 3).y(), 0.0, 0.1);  // straight through, the cheapest way
  EXPECT_THROW(CostToGo(g, {6, 0}, -1.0), std::invalid_argument);
}

TEST(CostToGo, AGoalOutsideTheGridIsReachedThroughItsBorder) {
  const CostToGo c(openField(), {40, 0});
  EXPECT_NEAR(c.at({0, 0}), 40.0, 0.2);
  EXPECT_TRUE(c.aim({0, 0}, 4).isApprox(Eigen::Vector2d(4, 0), 0.05));
  // Near the border the aim leaves the grid along the line to the goal.
  EXPECT_NEAR(c.aim({9.5, 0}, 4).x(), 13.5, 0.1);
}

TEST(CostToGo, AnEnclosedGoalLeavesTheAimAtTheGoal) {
  OccupancyGrid g = openField();
  for (int j = 0; j < g.height; ++j) {
    for (int i = 0; i < g.width; ++i) {
      const double x = g.origin.x() + (i + 0.5) * g.resolution;
      const double y = g.origin.y() + (j + 0.5) * g.resolution;
      const double r = std::hypot(x - 5, y);
      if (r > 1.0 && r < 1.3) g.cell(i, j) = 1;  // a ring round the goal
    }
  }
  const CostToGo c(g, {5, 0});
  EXPECT_FALSE(std::isfinite(c.at({0, 0})));
  EXPECT_EQ(c.aim({0, 0}, 3), Eigen::Vector2d(5, 0));
}

TEST(CostToGo, TurnsTheDirectiveRegionAroundAWall) {
  // Straight 2.5 m trajectories fanned over +-60 degrees: the one straight ahead ends
  // at the wall's foot, inside the paper's region; the cost-to-go's region lies off
  // the axis, towards an end of the wall.
  std::vector<Trajectory> ts;
  for (int k = -6; k <= 6; ++k) {
    Trajectory t;
    const double a = k * M_PI / 18;
    for (int h = 1; h <= 10; ++h)
      t.positions.emplace_back(0.25 * h * std::cos(a), 0.25 * h * std::sin(a));
    ts.push_back(t);
  }
  const TrajectoryLibrary library(ts);
  const auto free = [](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
    out.assign(p.size(), 0.f);
  };
  const CostToGo c(wallAhead(), {6, 0});
  HybridPlannerParams paper;
  HybridPlannerParams ours = paper;
  ours.cost_to_go_lookahead = 4.5;
  const Plan a = HybridPlanner(paper).plan(library, {0, 0, 0}, {6, 0}, free, std::nullopt, &c);
  const Plan b = HybridPlanner(ours).plan(library, {0, 0, 0}, {6, 0}, free, std::nullopt, &c);
  EXPECT_EQ(a.aim, Eigen::Vector2d(6, 0));
  EXPECT_NEAR(a.trajectory.positions.back().y(), 0.0, 1e-9);  // straight at the wall
  EXPECT_GT(std::abs(b.aim.y()), 1.0);
  EXPECT_GT(std::abs(b.trajectory.positions.back().y()), 0.8);
}

TEST(CostToGo, ItsTermPrefersProgressAlongIt) {
  // Two ends inside a wide region: the one nearer the goal along the cost-to-go wins
  // once the term has weight, although the learner prefers the other.
  std::vector<Trajectory> ts(2);
  for (int h = 1; h <= 10; ++h) {
    ts[0].positions.emplace_back(0.1 * h, 0.0);  // 1 m ahead
    ts[1].positions.emplace_back(0.2 * h, 0.0);  // 2 m ahead
  }
  const TrajectoryLibrary library(ts);
  const auto free = [](const std::vector<Eigen::Vector2d>& p, std::vector<float>& out) {
    out.assign(p.size(), 0.f);
  };
  const CostToGo c(openField(), {8, 0});
  HybridPlannerParams params;
  params.phi = 0.5;
  params.directive.width = 20;
  params.directive.length = 20;
  const std::vector<double> log_q{0.0, -1.0};
  EXPECT_EQ(HybridPlanner(params).plan(library, {0, 0, 0}, {8, 0}, free, log_q, &c).index, 0u);
  params.cost_to_go_weight = 2.0;
  const Plan p = HybridPlanner(params).plan(library, {0, 0, 0}, {8, 0}, free, log_q, &c);
  EXPECT_EQ(p.index, 1u);
  EXPECT_NEAR(p.costs[1].cost_to_go - p.costs[0].cost_to_go, -2.0, 0.05);
}

namespace {

// Dijkstra with a binary heap, as the cost-to-go was first written: the reference.
// Seeds: the goal's cell, or every border cell at its distance to a goal outside.
std::vector<float> heapDijkstra(const OccupancyGrid& g, const Eigen::Vector2d& goal,
                                float blocked) {
  const int di[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  auto passable = [&](int i, int j) {
    return g.inside(i, j) && (std::isfinite(blocked) || !g.isBlocked(i, j));
  };
  std::vector<float> d(g.cells(), INFINITY);
  using Entry = std::pair<float, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  auto seed = [&](int i, int j, float value) {
    if (!passable(i, j) || !(value < d[g.index(i, j)])) return;
    d[g.index(i, j)] = value;
    open.push({value, g.index(i, j)});
  };
  int gi, gj;
  if (g.cellOf(goal, gi, gj)) {
    seed(gi, gj, 0.f);
  } else {
    for (int j = 0; j < g.height; ++j) {
      for (int i = 0; i < g.width; ++i) {
        if (i == 0 || j == 0 || i == g.width - 1 || j == g.height - 1)
          seed(i, j, static_cast<float>((g.cellCenter(i, j) - goal).norm()));
      }
    }
  }
  const float r = static_cast<float>(g.resolution);
  while (!open.empty()) {
    const auto [du, u] = open.top();
    open.pop();
    if (du > d[u]) continue;
    int ui, uj;
    g.cellOfIndex(u, ui, uj);
    for (int n = 0; n < 8; ++n) {
      const int vi = ui + di[n], vj = uj + dj[n];
      if (!passable(vi, vj) || (n >= 4 && !(passable(vi, uj) && passable(ui, vj)))) continue;
      const std::size_t v = g.index(vi, vj);
      const float step = n < 4 ? r : r * std::sqrt(2.f);
      const int crossing = (g.data[u] != 0) + (g.data[v] != 0);
      const float price = crossing ? step * (1.0f + 0.5f * crossing * blocked) : step;
      if (du + price < d[v]) {
        d[v] = du + price;
        open.push({d[v], v});
      }
    }
  }
  return d;
}

}  // namespace

// The bucket queue must give the heap's distances to the last bit: the planner's
// decisions, and so every recorded episode, rest on them.
TEST(CostToGo, BucketQueueGivesDijkstrasDistancesExactly) {
  std::mt19937 rng(3);
  for (float blocked : {4.0f, 0.5f, INFINITY}) {
    for (const Eigen::Vector2d& goal : {Eigen::Vector2d(2.05, -1.95), Eigen::Vector2d(31.0, 7.0)}) {
      OccupancyGrid g = openField();
      std::bernoulli_distribution wall(0.25);
      for (auto& c : g.data) c = wall(rng);
      g.cell(120, 80) = 0;  // the goal's cell when it is inside
      const CostToGo c(g, goal, blocked);
      const std::vector<float> want = heapDijkstra(g, goal, blocked);
      int finite = 0;
      for (std::size_t k = 0; k < want.size(); ++k) {
        finite += std::isfinite(want[k]);
        ASSERT_EQ(c.distances()[k], want[k]) << "cell " << k << ", blocked cost " << blocked;
      }
      EXPECT_GT(finite, 10000);
    }
  }
}

// A query searches only as far as it needs, and what it answers is final: the same
// as the whole search's, whatever queries came before (the planner's decisions
// depend on it as on the distances themselves).
TEST(CostToGo, QueriesGiveTheWholeSearchsDistances) {
  std::mt19937 rng(5);
  for (float blocked : {4.0f, INFINITY}) {
    for (const Eigen::Vector2d& goal : {Eigen::Vector2d(2.05, -1.95), Eigen::Vector2d(31.0, 7.0)}) {
      OccupancyGrid g = openField();
      std::bernoulli_distribution wall(0.2);
      for (auto& c : g.data) c = wall(rng);
      const std::vector<float> want = heapDijkstra(g, goal, blocked);
      const CostToGo whole(g, goal, blocked);
      whole.distances();
      const CostToGo lazy(g, goal, blocked);
      std::uniform_real_distribution<double> xy(-10.5, 10.5);
      for (int q = 0; q < 300; ++q) {
        const Eigen::Vector2d p(xy(rng), xy(rng));
        int i, j;
        const float expected = g.cellOf(p, i, j) ? want[g.index(i, j)] : INFINITY;
        ASSERT_EQ(static_cast<float>(lazy.at(p)), expected) << "query " << q;
        if (q % 10 == 0) {
          ASSERT_EQ(lazy.aim(p, 3.0), whole.aim(p, 3.0)) << "query " << q;
        }
      }
      EXPECT_EQ(lazy.distances(), want);
    }
  }
}

TEST(CostToGo, RefusesABlockedCostBeyondItsQueue) {
  EXPECT_THROW(CostToGo(openField(), {0, 0}, 2e4), std::invalid_argument);
  EXPECT_NO_THROW(CostToGo(openField(), {0, 0}, 1e4));
}
