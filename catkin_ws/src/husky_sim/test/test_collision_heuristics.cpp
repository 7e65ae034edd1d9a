#include <gtest/gtest.h>

#include <stdexcept>

#include "husky_sim/collision_heuristics.hpp"

using husky_sim::CollisionHeuristics;
using husky_sim::CollisionHeuristicsParams;
using husky_sim::Event;
using husky_sim::EventType;

namespace {

constexpr double kDt = 1.0 / 30.0;  // simulator frame

// Drives a heuristic with positions from `path(t)` until the first event or `duration`.
template <typename Path>
std::vector<Event> run(CollisionHeuristics& heuristics, Path path, double duration,
                       double roll = 0.0, double pitch = 0.0) {
  heuristics.reset(0.0, path(0.0));
  for (int i = 1; i * kDt <= duration; ++i) {
    const double t = i * kDt;
    auto events = heuristics.update(t, path(t), roll, pitch);
    if (!events.empty()) return events;
  }
  return {};
}

}  // namespace

TEST(CollisionHeuristics, StationaryRobotIsStuckAfterFourSeconds) {
  CollisionHeuristics heuristics;
  auto events = run(
      heuristics, [](double) { return Eigen::Vector2d(2.0, 1.0); }, 20.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::Stuck);
  EXPECT_NEAR(events[0].time, 4.0, 2 * kDt);
  EXPECT_GT(events[0].value, 4.0);
}

TEST(CollisionHeuristics, DrivingAtOneMetrePerSecondFiresNothing) {
  CollisionHeuristics heuristics;
  auto events = run(
      heuristics, [](double t) { return Eigen::Vector2d(t, 0.0); }, 30.0);
  EXPECT_TRUE(events.empty());
}

TEST(CollisionHeuristics, CreepingIsTrappedAfterTheWindow) {
  // 0.2 m/s: never stationary, but only 2 m in 10 s.
  CollisionHeuristics heuristics;
  auto events = run(
      heuristics, [](double t) { return Eigen::Vector2d(0.2 * t, 0.0); }, 30.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::Trapped);
  EXPECT_NEAR(events[0].time, 10.0, 2 * kDt);
  EXPECT_NEAR(events[0].value, 2.0, 0.05);
}

TEST(CollisionHeuristics, OscillatingInPlaceIsTrapped) {
  // Long path length, small net displacement.
  CollisionHeuristics heuristics;
  auto events = run(
      heuristics, [](double t) { return Eigen::Vector2d(std::sin(t), 0.0); }, 30.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::Trapped);
}

TEST(CollisionHeuristics, TiltBeyondThresholdCapsizes) {
  CollisionHeuristicsParams params;
  params.capsize_angle = 0.8;
  CollisionHeuristics heuristics(params);
  auto moving = [](double t) { return Eigen::Vector2d(t, 0.0); };
  EXPECT_TRUE(run(heuristics, moving, 5.0, 0.79, -0.79).empty());
  auto events = run(heuristics, moving, 5.0, 0.1, -0.81);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::Capsized);
  EXPECT_NEAR(events[0].value, 0.81, 1e-12);
  EXPECT_NEAR(events[0].time, kDt, 1e-12);
}

TEST(CollisionHeuristics, EachEventFiresOncePerEpisode) {
  CollisionHeuristics heuristics;
  heuristics.reset(0.0, Eigen::Vector2d::Zero());
  int stuck = 0;
  for (int i = 1; i < 600; ++i) {
    for (const Event& e : heuristics.update(i * kDt, Eigen::Vector2d::Zero(), 0, 0)) {
      stuck += e.type == EventType::Stuck;
    }
  }
  EXPECT_EQ(stuck, 1);
  heuristics.reset(100.0, Eigen::Vector2d::Zero());
  auto events = heuristics.update(104.5, Eigen::Vector2d::Zero(), 0, 0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::Stuck);
}

TEST(CollisionHeuristics, ImpossibleParametersAreRejectedByName) {
  CollisionHeuristicsParams params;
  params.trapped_window = -1.0;
  try {
    CollisionHeuristics heuristics(params);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trapped_window"), std::string::npos);
  }
}
