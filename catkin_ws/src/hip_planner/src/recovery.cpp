#include "hip_planner/recovery.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hip_planner/param_checks.hpp"

namespace hip_planner {

void RecoveryParams::validate() const {
  const auto positive = [](double v, const char* name) { requirePositive("recovery", name, v); };
  positive(stall_window, "stall_window");
  positive(stall_distance, "stall_distance");
  requireNonNegative("recovery", "stall_command", stall_command);
  positive(progress_window, "progress_window");
  positive(progress_distance, "progress_distance");
  positive(backup_distance, "backup_distance");
  positive(backup_speed, "backup_speed");
  positive(backup_timeout, "backup_timeout");
  positive(blocked_radius, "blocked_radius");
  requireNonNegative("recovery", "blocked_ahead", blocked_ahead);
  if (max_attempts < 0) throw std::invalid_argument("recovery: max_attempts must be >= 0");
  if (boxed_replans < 0) throw std::invalid_argument("recovery: boxed_replans must be >= 0");
  if (boxed_min_lethal < 1) throw std::invalid_argument("recovery: boxed_min_lethal must be >= 1");
  if (boxed_max_attempts < 0)
    throw std::invalid_argument("recovery: boxed_max_attempts must be >= 0");
}

Recovery::Recovery(const RecoveryParams& params) : params_(params) { params_.validate(); }

void Recovery::setParams(const RecoveryParams& params) {
  params.validate();
  params_ = params;
  if (!params_.enabled) backing_up_ = false;
}

void Recovery::reset() {
  samples_.clear();
  blocked_.clear();
  attempts_ = boxed_attempts_ = boxed_run_ = 0;
  backing_up_ = false;
}

double Recovery::displacement(double time, double window) const {
  if (samples_.empty() || time - samples_.front().time < window - 1e-9) return -1.0;
  // The newest sample at least `window` old.
  auto it = std::upper_bound(samples_.begin(), samples_.end(), time - window + 1e-9,
                             [](double t, const Sample& s) { return t < s.time; });
  --it;
  return (samples_.back().position - it->position).norm();
}

double Recovery::meanCommand(double time, double window) const {
  double sum = 0;
  int n = 0;
  for (auto it = samples_.rbegin(); it != samples_.rend() && it->time > time - window + 1e-9;
       ++it, ++n) {
    sum += std::abs(it->command);
  }
  return n ? sum / n : 0.0;
}

RecoveryTrigger Recovery::check(double time, const Pose2D& pose, double commanded_speed) {
  if (!params_.enabled || backing_up_) return {};
  samples_.push_back({time, {pose.x, pose.y}, commanded_speed});
  const double keep = std::max(params_.stall_window, params_.progress_window) + 1.0;
  while (samples_.size() > 2 && time - samples_[1].time >= keep) samples_.pop_front();
  char why[120];
  const double stalled = displacement(time, params_.stall_window);
  if (stalled >= 0 && stalled < params_.stall_distance &&
      meanCommand(time, params_.stall_window) >= params_.stall_command) {
    std::snprintf(why, sizeof why, "stalled: %.2f m in %.1f s at %.2f m/s commanded", stalled,
                  params_.stall_window, meanCommand(time, params_.stall_window));
    return {RecoveryTrigger::Kind::Stalled, why};
  }
  const double moved = displacement(time, params_.progress_window);
  if (moved >= 0 && moved < params_.progress_distance) {
    std::snprintf(why, sizeof why, "no progress: %.2f m in %.1f s", moved, params_.progress_window);
    return {RecoveryTrigger::Kind::NoProgress, why};
  }
  return {};
}

RecoveryTrigger Recovery::wouldTrigger(double time, const Pose2D& pose,
                                       double commanded_speed) const {
  Recovery copy = *this;  // a few seconds of samples
  return copy.check(time, pose, commanded_speed);
}

bool Recovery::boxedDue(int least_lethal) {
  if (!params_.enabled || params_.boxed_replans == 0 || backing_up_) return false;
  boxed_run_ = least_lethal >= params_.boxed_min_lethal ? boxed_run_ + 1 : 0;
  if (boxed_run_ < params_.boxed_replans || boxed_attempts_ >= params_.boxed_max_attempts)
    return false;
  // Only along a driven path: boxed in where the goal found it (tall grass round the
  // start), backing up would be into the unknown and cost the progress it has not made.
  double driven = 0;
  for (std::size_t k = 1; k < samples_.size(); ++k)
    driven += (samples_[k].position - samples_[k - 1].position).norm();
  return driven >= params_.backup_distance;
}

void Recovery::begin(double time, const Pose2D& pose, const std::optional<Eigen::Vector2d>& towards,
                     bool back_up) {
  ++attempts_;
  start(time, pose, towards, back_up);
}

void Recovery::beginBoxed(double time, const Pose2D& pose,
                          const std::optional<Eigen::Vector2d>& towards) {
  ++boxed_attempts_;
  start(time, pose, towards, true);
}

void Recovery::start(double time, const Pose2D& pose, const std::optional<Eigen::Vector2d>& towards,
                     bool back_up) {
  boxed_run_ = 0;
  const Eigen::Vector2d here(pose.x, pose.y);
  const Eigen::Vector2d heading(std::cos(pose.yaw), std::sin(pose.yaw));
  Eigen::Vector2d ahead = heading;
  if (towards && (*towards - here).norm() > 0.1) ahead = (*towards - here).normalized();
  blocked_.push_back({here + params_.blocked_ahead * ahead, params_.blocked_radius});
  // The point backup_distance back along the driven path (straight back when the
  // robot has not driven so far).
  backup_target_ = here - params_.backup_distance * heading;
  double along = 0;
  for (auto it = samples_.rbegin(); samples_.size() > 1 && it + 1 != samples_.rend(); ++it) {
    along += ((it + 1)->position - it->position).norm();
    if (along >= params_.backup_distance) {
      backup_target_ = (it + 1)->position;
      break;
    }
  }
  if (!back_up) {
    samples_.clear();  // the windows restart here
    samples_.push_back({time, here, 0.0});
    return;
  }
  backing_up_ = true;
  backup_start_time_ = time;
  backup_start_ = here;
}

Command Recovery::command(double time, const Pose2D& pose) {
  if (!backing_up_) return {};
  const Eigen::Vector2d here(pose.x, pose.y);
  const Eigen::Vector2d to_target = backup_target_ - here;
  if ((here - backup_start_).norm() >= params_.backup_distance || to_target.norm() < 0.1 ||
      time - backup_start_time_ >= params_.backup_timeout - 1e-9) {
    backing_up_ = false;
    samples_.clear();  // the windows restart where the attempt ended
    samples_.push_back({time, here, 0.0});
    return {};
  }
  // Reverse with the rear towards the target.
  const double rear = pose.yaw + M_PI;
  const double error = std::remainder(std::atan2(to_target.y(), to_target.x()) - rear, 2.0 * M_PI);
  Command c;
  c.v = -params_.backup_speed;
  c.w = std::clamp(2.0 * error, -1.0, 1.0);
  return c;
}

bool Recovery::isBlocked(const Eigen::Vector2d& p) const {
  for (const BlockedDisc& d : blocked_)
    if ((p - d.centre).norm() <= d.radius) return true;
  return false;
}

OccupancyGrid Recovery::stamped(const OccupancyGrid& grid) const {
  OccupancyGrid out = grid;
  for (const BlockedDisc& d : blocked_) {
    const int r = static_cast<int>(std::ceil(d.radius / grid.resolution));
    int ci, cj;
    grid.cellOf(d.centre, ci, cj);
    for (int j = cj - r; j <= cj + r; ++j) {
      for (int i = ci - r; i <= ci + r; ++i) {
        if (out.inside(i, j) && (out.cellCenter(i, j) - d.centre).norm() <= d.radius)
          out.cell(i, j) = 1;
      }
    }
  }
  return out;
}

}  // namespace hip_planner
