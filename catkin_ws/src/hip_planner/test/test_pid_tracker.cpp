#include <gtest/gtest.h>

#include <cmath>

#include "hip_planner/pid_tracker.hpp"

using namespace hip_planner;

namespace {

// Unicycle kinematics, integrated at 100 Hz, commands at 10 Hz.
Pose2D follow(PidTracker& pid, const Trajectory& plan, Pose2D pose, double seconds,
              double* max_error = nullptr) {
  pid.setPlan(plan, pose, 0.0);
  Command cmd;
  for (int k = 0; k < static_cast<int>(seconds * 100); ++k) {
    const double t = k * 0.01;
    if (k % 10 == 0) cmd = pid.update(t, pose, 0.1);
    pose.x += cmd.v * std::cos(pose.yaw) * 0.01;
    pose.y += cmd.v * std::sin(pose.yaw) * 0.01;
    pose.yaw += cmd.w * 0.01;
    if (max_error && t > 1.0 && t < 2.0) {
      *max_error = std::max(*max_error, (pid.target(t) - Eigen::Vector2d(pose.x, pose.y)).norm());
    }
  }
  return pose;
}

Trajectory arc(double speed, double yaw_rate) {
  Trajectory t;
  double x = 0, y = 0, yaw = 0;
  for (int h = 1; h <= 10; ++h) {
    for (int s = 0; s < 20; ++s) {
      x += speed * std::cos(yaw) * 0.01;
      y += speed * std::sin(yaw) * 0.01;
      yaw += yaw_rate * 0.01;
    }
    t.positions.emplace_back(x, y);
  }
  return t;
}

}  // namespace

TEST(PidTracker, ConvergesOnAStraightPlan) {
  PidTracker pid;
  const Pose2D end = follow(pid, arc(0.8, 0.0), {0, 0, 0}, 4.0);
  EXPECT_NEAR(end.x, 1.6, 0.05);  // the plan's end
  EXPECT_NEAR(end.y, 0.0, 0.02);
}

TEST(PidTracker, TracksAnArcAndEndsAtItsEnd) {
  PidTracker pid;
  const Trajectory plan = arc(0.8, 0.6);
  double max_error = 0;
  const Pose2D end = follow(pid, plan, {0, 0, 0}, 5.0, &max_error);
  EXPECT_LT((Eigen::Vector2d(end.x, end.y) - plan.positions.back()).norm(), 0.1);
  EXPECT_LT(max_error, 0.5);  // lags by about the lookahead and no more
}

TEST(PidTracker, RecoversFromAHeadingError) {
  PidTracker pid;
  const Pose2D end = follow(pid, arc(0.8, 0.0), {0, 0, 1.0}, 6.0);  // starts 57 degrees off
  EXPECT_NEAR(end.x, 1.6, 0.15);
  EXPECT_NEAR(end.y, 0.0, 0.15);
}

TEST(PidTracker, RespectsTheHuskysLimits) {
  PidParams params;
  PidTracker pid(params);
  pid.setPlan(arc(5.0, 3.0), {0, 0, 0}, 0.0);  // far too fast a plan
  Command last;
  for (int k = 0; k < 30; ++k) {
    const Command c = pid.update(0.1 * k, {0, 0, 0}, 0.1);
    EXPECT_LE(c.v, params.max_speed + 1e-12);
    EXPECT_GE(c.v, 0.0);
    EXPECT_LE(std::abs(c.w), params.max_yaw_rate + 1e-12);
    EXPECT_LE(std::abs(c.v - last.v), params.max_acceleration * 0.1 + 1e-12);
    EXPECT_LE(std::abs(c.w - last.w), params.max_yaw_acceleration * 0.1 + 1e-12);
    last = c;
  }
}
