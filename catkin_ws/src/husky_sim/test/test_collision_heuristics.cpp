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

namespace {

// Feeds (t, path(t), tilt(t)) from t0 (exclusive) to t1 and returns every event.
template <typename Path, typename Tilt>
std::vector<Event> feed(CollisionHeuristics& heuristics, double t0, double t1, Path path,
                        Tilt tilt) {
  std::vector<Event> all;
  for (int i = 1; t0 + i * kDt <= t1 + 1e-9; ++i) {
    const double t = t0 + i * kDt;
    for (const Event& e : heuristics.update(t, path(t), tilt(t), 0.0)) all.push_back(e);
  }
  return all;
}

int count(const std::vector<Event>& events, EventType type) {
  int n = 0;
  for (const Event& e : events) n += e.type == type;
  return n;
}

}  // namespace

TEST(CollisionHeuristics, EachEventFiresOnceUntilReset) {
  // 21 s standing still: stuck once and trapped once, not every window.
  CollisionHeuristics heuristics;
  heuristics.reset(0.0, Eigen::Vector2d::Zero());
  const auto still = [](double) { return Eigen::Vector2d::Zero(); };
  const auto upright = [](double) { return 0.0; };
  const auto events = feed(heuristics, 0.0, 21.0, still, upright);
  EXPECT_EQ(count(events, EventType::Stuck), 1);
  EXPECT_EQ(count(events, EventType::Trapped), 1);
  // After a reset both can fire again.
  heuristics.reset(21.0, Eigen::Vector2d::Zero());
  EXPECT_EQ(count(feed(heuristics, 21.0, 26.0, still, upright), EventType::Stuck), 1);
}

TEST(CollisionHeuristics, ResetRestartsEveryWindow) {
  // A new goal after 9 s of creeping: no "trapped" on evidence from the old goal.
  CollisionHeuristics heuristics;
  const auto creeping = [](double t) { return Eigen::Vector2d(0.2 * t, 0.0); };
  const auto upright = [](double) { return 0.0; };
  heuristics.reset(0.0, creeping(0.0));
  EXPECT_TRUE(feed(heuristics, 0.0, 9.0, creeping, upright).empty());
  heuristics.reset(9.0, creeping(9.0));
  const auto events = feed(heuristics, 9.0, 25.0, creeping, upright);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, EventType::Trapped);
  EXPECT_NEAR(events[0].time, 19.0, 2 * kDt);
  // The same after standing still: stuck counts from the reset, not from before it.
  const auto still = [](double) { return Eigen::Vector2d(1.0, 1.0); };
  heuristics.reset(100.0, still(0.0));
  EXPECT_TRUE(feed(heuristics, 100.0, 103.0, still, upright).empty());
  heuristics.reset(103.0, still(0.0));
  const auto later = feed(heuristics, 103.0, 107.5, still, upright);
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].type, EventType::Stuck);
  EXPECT_NEAR(later[0].time, 107.0, 2 * kDt);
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
