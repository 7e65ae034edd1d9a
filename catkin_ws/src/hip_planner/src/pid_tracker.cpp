#include "hip_planner/pid_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hip_planner {

void PidParams::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("pid: ") + name + " must be positive, got " +
                                  std::to_string(v));
    }
  };
  positive(max_speed, "max_speed");
  positive(max_acceleration, "max_acceleration");
  positive(max_yaw_rate, "max_yaw_rate");
  positive(max_yaw_acceleration, "max_yaw_acceleration");
  positive(integral_limit, "integral_limit");
  if (lookahead < 0) throw std::invalid_argument("pid: lookahead must be >= 0");
}

PidTracker::PidTracker(const PidParams& params) : params_(params) { params_.validate(); }

void PidTracker::setPlan(const Trajectory& plan, const Pose2D& start, double start_time) {
  if (plan.positions.empty()) throw std::invalid_argument("pid: empty plan");
  plan_ = plan;
  start_ = Eigen::Vector2d(start.x, start.y);
  start_time_ = start_time;
  has_plan_ = true;
  integral_speed_ = integral_yaw_ = 0;
}

Eigen::Vector2d PidTracker::target(double time) const {
  const double s = (time - start_time_) / plan_.dt;  // 0 at the start, k + 1 at position k
  if (s <= 0) return start_;
  const int n = static_cast<int>(plan_.positions.size());
  if (s >= n) return plan_.positions.back();
  const int k = static_cast<int>(std::floor(s));
  const Eigen::Vector2d a = k == 0 ? start_ : plan_.positions[k - 1];
  return a + (s - k) * (plan_.positions[k] - a);
}

Command PidTracker::update(double time, const Pose2D& robot, double dt) {
  if (!has_plan_ || !(dt > 0)) return last_;
  const Eigen::Vector2d here(robot.x, robot.y);
  // Steering: towards where the plan will be `lookahead` from now.
  const Eigen::Vector2d d = target(time + params_.lookahead) - here;
  const Eigen::Vector2d seen = robot.toRobot(d);
  const double along = seen.x(), across = seen.y();
  const double yaw_error = d.norm() > 0.05 ? std::atan2(across, along) : 0.0;
  // Speed: the plan's own speed now (feed-forward) plus P(ID) on how far the robot
  // is behind where the plan is now. Without the feed-forward a fresh plan at each
  // 1 Hz replan starts with a small error and the robot settled at half the plan's
  // speed (seen in the demo).
  const Eigen::Vector2d now_error = target(time) - here;
  const double speed_error = robot.toRobot(now_error).x();
  const double feed_forward = (target(time + 0.05) - target(time - 0.05)).norm() / 0.1;
  integral_speed_ = std::clamp(integral_speed_ + speed_error * dt, -params_.integral_limit,
                               params_.integral_limit);
  integral_yaw_ =
      std::clamp(integral_yaw_ + yaw_error * dt, -params_.integral_limit, params_.integral_limit);
  double v = feed_forward + params_.kp_speed * speed_error + params_.ki_speed * integral_speed_ +
             params_.kd_speed * (speed_error - previous_speed_error_) / dt;
  double w = params_.kp_yaw * yaw_error + params_.ki_yaw * integral_yaw_ +
             params_.kd_yaw * (yaw_error - previous_yaw_error_) / dt;
  previous_speed_error_ = speed_error;
  previous_yaw_error_ = yaw_error;
  // Forward only (the library's plans go forward), slower while turning hard.
  v = std::clamp(v, 0.0, params_.max_speed) * std::max(0.0, std::cos(yaw_error));
  w = std::clamp(w, -params_.max_yaw_rate, params_.max_yaw_rate);
  // Acceleration limits against the previous command.
  v = last_.v +
      std::clamp(v - last_.v, -params_.max_acceleration * dt, params_.max_acceleration * dt);
  w = last_.w + std::clamp(w - last_.w, -params_.max_yaw_acceleration * dt,
                           params_.max_yaw_acceleration * dt);
  last_ = {v, w};
  return last_;
}

}  // namespace hip_planner
