#include <gtest/gtest.h>

#include <cmath>

#include "hip_planner/recovery.hpp"

using namespace hip_planner;

namespace {

RecoveryParams on() {
  RecoveryParams p;
  p.enabled = true;
  return p;
}

}  // namespace

TEST(Recovery, OffNeverTriggers) {
  Recovery r;  // enabled = false
  r.reset();
  for (int k = 0; k <= 100; ++k) EXPECT_FALSE(r.check(0.1 * k, Pose2D{0, 0, 0}, 1.0));
}

TEST(Recovery, AStallTriggersOnceItsWindowIsFull) {
  Recovery r(on());
  r.reset();
  RecoveryTrigger trigger;
  double t = 0;
  for (; t < 1.45; t += 0.1) EXPECT_FALSE(r.check(t, Pose2D{0.001 * t, 0, 0}, 0.5)) << t;
  for (; !trigger && t < 3.0; t += 0.1) trigger = r.check(t, Pose2D{0.001 * t, 0, 0}, 0.5);
  EXPECT_NEAR(t, 1.6, 0.06);  // the first check 1.5 s after the first sample
  EXPECT_EQ(trigger.kind, RecoveryTrigger::Kind::Stalled);
  EXPECT_EQ(trigger.why.rfind("stalled", 0), 0u) << trigger.why;
}

TEST(Recovery, TurningOnTheSpotIsNoStall) {
  // Commanded 0.1 m/s (a turn in place, or slowing at the goal): below stall_command.
  Recovery r(on());
  r.reset();
  for (int k = 0; k <= 50; ++k) EXPECT_FALSE(r.check(0.1 * k, Pose2D{0, 0, 0.2 * k}, 0.1));
}

TEST(Recovery, DrivingOnNeverTriggersButDitheringDoes) {
  Recovery r(on());
  r.reset();
  for (int k = 0; k <= 200; ++k) {  // 20 s at 0.5 m/s
    EXPECT_FALSE(r.check(0.1 * k, Pose2D{0.05 * k, 0, 0}, 0.5)) << k;
  }
  // Circling, 0.9 m radius at 0.5 m/s: 1.15 m over 2.5 s (not stalled), 1.8 m at
  // most over 6 s (no progress).
  RecoveryTrigger trigger;
  double t = 20.0;
  for (int k = 1; k <= 80 && !trigger; ++k) {
    t = 20.0 + 0.1 * k;
    const double a = 0.5 * 0.1 * k / 0.9;
    trigger = r.check(t, Pose2D{10.0 + 0.9 * std::sin(a), 0.9 - 0.9 * std::cos(a), a}, 0.5);
  }
  EXPECT_EQ(trigger.kind, RecoveryTrigger::Kind::NoProgress);
  EXPECT_EQ(trigger.why.rfind("no progress", 0), 0u) << trigger.why;
  EXPECT_GT(t, 24.0);  // not before the circling has cut the window's displacement
  EXPECT_LT(t, 26.05);
}

TEST(Recovery, BacksUpAlongTheDrivenPathAndMarksWhereItStalled) {
  Recovery r(on());
  r.reset();
  // Drove north 3 m along x = 0, then east 0.5 m, facing east; then stalled.
  double t = 0;
  for (int k = 0; k <= 30; ++k, t += 0.1) r.check(t, Pose2D{0, 0.1 * k, M_PI / 2}, 1.0);
  for (int k = 1; k <= 5; ++k, t += 0.1) r.check(t, Pose2D{0.1 * k, 3.0, 0}, 1.0);
  Pose2D pose{0.5, 3.0, 0};
  r.begin(t, pose);
  ASSERT_EQ(r.blocked().size(), 1u);
  EXPECT_NEAR(r.blocked()[0].centre.x(), 0.5 + r.params().blocked_ahead, 1e-9);  // heading
  EXPECT_NEAR(r.blocked()[0].centre.y(), 3.0, 1e-9);
  EXPECT_EQ(r.attempts(), 1);
  // A unicycle following the commands: it reverses towards (0, 2.5), 1 m back along the path.
  int steps = 0;
  while (r.backingUp() && steps < 100) {
    const Command c = r.command(t, pose);
    EXPECT_LE(c.v, 0.0);
    pose.x += 0.1 * c.v * std::cos(pose.yaw);
    pose.y += 0.1 * c.v * std::sin(pose.yaw);
    pose.yaw += 0.1 * c.w;
    t += 0.1;
    ++steps;
  }
  EXPECT_FALSE(r.backingUp());
  EXPECT_LT(steps, 30);  // before the 3-s timeout
  // It reversed to (0, 2.7), 0.8 m back along the path (0.58 m as the crow flies), not
  // straight on west.
  EXPECT_LT(std::hypot(pose.x, pose.y - 2.7), 0.15) << pose.x << ", " << pose.y;
  // The windows restart where the attempt ended.
  EXPECT_FALSE(r.check(t, pose, 0.5));
}

TEST(Recovery, AnAttemptThatCannotBackUpEndsAtItsTimeout) {
  Recovery r(on());
  r.reset();
  const Pose2D wedged{0, 0, 0};
  r.begin(0.0, wedged);
  double t = 0;
  while (r.backingUp() && t < 10) r.command(t += 0.1, wedged);
  EXPECT_NEAR(t, r.params().backup_timeout, 0.11);
}

TEST(Recovery, StampsItsDiscsIntoAGridAndForgetsThemAtANewGoal) {
  Recovery r(on());
  r.reset();
  r.begin(0.0, Pose2D{1.0, 1.0, 0});  // disc at (1.8, 1.0), radius 0.5
  OccupancyGrid g;
  g.resolution = 0.1;
  g.origin = {0, 0};
  g.width = g.height = 30;
  g.data.assign(900, 0);
  const OccupancyGrid s = r.stamped(g);
  int set = 0;
  for (std::uint8_t v : s.data) set += v != 0;
  EXPECT_NEAR(set, M_PI * 25, 8);  // ~78 cells of 0.01 m^2
  int i, j;
  s.cellOf({1.8, 1.0}, i, j);
  EXPECT_NE(s.cell(i, j), 0);
  s.cellOf({1.0, 1.0}, i, j);
  EXPECT_EQ(s.cell(i, j), 0);  // not under the robot
  r.reset();
  EXPECT_TRUE(r.blocked().empty());
  EXPECT_EQ(r.attempts(), 0);
}

TEST(Recovery, BoxedInIsDueAfterReplansInARowAndCountedApart) {
  RecoveryParams p = on();
  p.boxed_replans = 2;
  p.boxed_min_lethal = 3;
  p.boxed_max_attempts = 1;
  Recovery r(p);
  r.reset();
  // Driven 0.5 m since the goal: no path to back along yet.
  double t = 0, x = 0;
  const auto drive = [&r, &t, &x](double metres) {  // east at 1 m/s, a sample each 0.1 m
    for (const double end = x + metres; x < end - 1e-9; x += 0.1, t += 0.1)
      r.check(t, Pose2D{x, 0, 0}, 1.0);
  };
  drive(0.6);  // samples 0 .. 0.5 m: no path of backup_distance to back along yet
  EXPECT_FALSE(r.boxedDue(5));
  EXPECT_FALSE(r.boxedDue(5));
  EXPECT_FALSE(r.boxedDue(5));
  drive(0.5);                   // 1 m driven
  EXPECT_FALSE(r.boxedDue(0));  // a clear trajectory: the run restarts
  EXPECT_FALSE(r.boxedDue(5));
  EXPECT_FALSE(r.boxedDue(2));  // below boxed_min_lethal: as clear
  EXPECT_FALSE(r.boxedDue(4));
  EXPECT_TRUE(r.boxedDue(3));
  r.beginBoxed(0.0, Pose2D{0, 0, 0}, Eigen::Vector2d(2, 0));
  EXPECT_TRUE(r.backingUp());
  EXPECT_EQ(r.boxedAttempts(), 1);
  EXPECT_EQ(r.attempts(), 0);  // max_attempts is for stalls and no progress
  EXPECT_EQ(r.blocked().size(), 1u);
  EXPECT_FALSE(r.boxedDue(5));                            // not while it backs up
  while (r.backingUp()) r.command(3.0, Pose2D{0, 0, 0});  // wedged: ends at its timeout
  EXPECT_FALSE(r.boxedDue(5));
  EXPECT_FALSE(r.boxedDue(5));  // its one attempt is spent
  drive(1.0);
  EXPECT_FALSE(r.boxedDue(5));  // driven again, but its one attempt is spent
  r.reset();
  EXPECT_EQ(r.boxedAttempts(), 0);
  drive(1.0);
  EXPECT_FALSE(r.boxedDue(5));
  EXPECT_TRUE(r.boxedDue(5));
  p.boxed_replans = 0;  // off
  Recovery off(p);
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(off.boxedDue(9));
}

TEST(Recovery, ParamsAreValidated) {
  RecoveryParams p = on();
  p.backup_speed = 0;
  EXPECT_THROW(Recovery{p}, std::invalid_argument);
  p = on();
  p.max_attempts = -1;
  EXPECT_THROW(Recovery{p}, std::invalid_argument);
  p = on();
  p.boxed_min_lethal = 0;
  EXPECT_THROW(Recovery{p}, std::invalid_argument);
  p = on();
  p.boxed_replans = -1;
  EXPECT_THROW(Recovery{p}, std::invalid_argument);
}

TEST(Recovery, WithoutBackingUpAnAttemptMarksTowardsWhereItDroveAndIsOver) {
  Recovery r(on());
  r.reset();
  r.begin(0.0, Pose2D{0, 0, 0}, Eigen::Vector2d(0, 2), /*back_up=*/false);
  EXPECT_FALSE(r.backingUp());
  EXPECT_EQ(r.attempts(), 1);
  ASSERT_EQ(r.blocked().size(), 1u);
  EXPECT_NEAR(r.blocked()[0].centre.x(), 0.0, 1e-9);  // towards (0, 2), not the heading
  EXPECT_NEAR(r.blocked()[0].centre.y(), r.params().blocked_ahead, 1e-9);
  EXPECT_FALSE(r.check(0.1, Pose2D{0, 0, 0}, 1.0));  // the windows restarted
}

TEST(Recovery, ReconfiguredItKeepsTheGoalsAttemptsAndSwitchedOffEndsTheOneUnderWay) {
  Recovery r(on());
  r.reset();
  double t = 0;
  for (int k = 0; k <= 20; ++k, t += 0.1) r.check(t, Pose2D{0.1 * k, 0, 0}, 1.0);
  r.begin(t, Pose2D{2.0, 0, 0});
  ASSERT_TRUE(r.backingUp());
  RecoveryParams more = on();
  more.max_attempts = 5;
  r.setParams(more);
  EXPECT_EQ(r.params().max_attempts, 5);
  EXPECT_EQ(r.attempts(), 1);
  EXPECT_EQ(r.blocked().size(), 1u);
  EXPECT_TRUE(r.backingUp());
  RecoveryParams bad = more;
  bad.backup_speed = -1.0;
  EXPECT_THROW(r.setParams(bad), std::invalid_argument);
  EXPECT_EQ(r.params().backup_speed, more.backup_speed);  // a refused change changes nothing
  r.setParams(RecoveryParams{});                          // off
  EXPECT_FALSE(r.backingUp());
  EXPECT_EQ(r.blocked().size(), 1u);  // the place stays marked for this goal
  for (int k = 0; k <= 100; ++k) EXPECT_FALSE(r.check(t + 0.1 * k, Pose2D{2.0, 0, 0}, 1.0));
}
