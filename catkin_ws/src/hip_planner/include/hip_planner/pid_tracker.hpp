// A PID position tracker for a timed plan (paper: "a simple position-tracking PID
// controller"): at time t it steers towards where the plan is at t + lookahead,
// with the heading error driving the yaw rate and the along-track distance the
// speed, within the Husky's velocity and acceleration limits.
#pragma once

#include "hip_planner/trajectory_library.hpp"

namespace hip_planner {

struct PidParams {
  double kp_speed = 1.2, ki_speed = 0.0, kd_speed = 0.0;  // on the along-track error (m)
  double kp_yaw = 2.5, ki_yaw = 0.0, kd_yaw = 0.15;       // on the heading error (rad)
  double lookahead = 0.4;                                 // s ahead on the plan
  double max_speed = 1.0, max_acceleration = 3.0;         // m/s, m/s^2 (Husky)
  double max_yaw_rate = 2.0, max_yaw_acceleration = 6.0;  // rad/s, rad/s^2 (Husky)
  double integral_limit = 1.0;                            // anti-windup bound
  void validate() const;  // throws std::invalid_argument naming the field
};

struct Command {
  double v = 0, w = 0;  // m/s forward, rad/s about +z
};

class PidTracker {
 public:
  explicit PidTracker(const PidParams& params = {});

  // A plan in the world frame whose position k is due at start_time + (k + 1) dt,
  // starting from `start` at start_time. Keeps the last command for the limits.
  void setPlan(const Trajectory& plan, const Pose2D& start, double start_time);
  // The command at `time` for a robot at `robot`, `dt` after the previous update.
  Command update(double time, const Pose2D& robot, double dt);
  // Where the plan is at `time` (interpolated; its end after it ends).
  Eigen::Vector2d target(double time) const;
  void stop() { last_ = Command{}; }
  // New gains and limits (validated); the plan and the last command stay.
  void setParams(const PidParams& params) {
    params.validate();
    params_ = params;
  }

 private:
  PidParams params_;
  Trajectory plan_;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  double start_time_ = 0;
  Command last_;
  double integral_speed_ = 0, integral_yaw_ = 0, previous_speed_error_ = 0, previous_yaw_error_ = 0;
  bool has_plan_ = false;
};

}  // namespace hip_planner
