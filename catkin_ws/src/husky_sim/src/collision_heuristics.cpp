#include "husky_sim/collision_heuristics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace husky_sim {

const char* toString(EventType type) {
  switch (type) {
    case EventType::Stuck:
      return "stuck";
    case EventType::Trapped:
      return "trapped";
    case EventType::Capsized:
      return "capsized";
    case EventType::Contact:
      return "contact";
    case EventType::SimFault:
      return "sim_fault";
  }
  return "unknown";
}

void CollisionHeuristicsParams::validate() const {
  auto positive = [](double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("collision heuristics: ") + name +
                                  " must be a positive number, got " + std::to_string(value));
    }
  };
  positive(stuck_time, "stuck_time");
  positive(stationary_radius, "stationary_radius");
  positive(trapped_window, "trapped_window");
  positive(trapped_distance, "trapped_distance");
  positive(capsize_angle, "capsize_angle");
  if (capsize_angle >= M_PI) {
    throw std::invalid_argument("collision heuristics: capsize_angle must be below pi rad, got " +
                                std::to_string(capsize_angle));
  }
}

CollisionHeuristics::CollisionHeuristics(const CollisionHeuristicsParams& params)
    : params_(params) {
  params_.validate();
}

void CollisionHeuristics::reset(double time, const Eigen::Vector2d& position) {
  start_time_ = time;
  anchor_ = {time, position};
  window_.clear();
  window_.push_back({time, position});
  for (bool& fired : fired_) fired = false;
}

std::vector<Event> CollisionHeuristics::update(double time, const Eigen::Vector2d& position,
                                               double roll, double pitch) {
  std::vector<Event> events;
  auto fire = [&](EventType type, double value) {
    bool& fired = fired_[static_cast<int>(type) - 1];
    if (fired) return;
    fired = true;
    events.push_back({type, time, position, value});
  };

  // Stuck: has not left a small disc around the last anchor for stuck_time.
  if ((position - anchor_.position).norm() > params_.stationary_radius) {
    anchor_ = {time, position};
  } else if (time - anchor_.time > params_.stuck_time) {
    fire(EventType::Stuck, time - anchor_.time);
  }

  // Trapped: net displacement over the last trapped_window below trapped_distance.
  // Only judged once a whole window has elapsed since the reset.
  window_.push_back({time, position});
  while (window_.size() > 1 && time - window_[1].time >= params_.trapped_window) {
    window_.pop_front();
  }
  if (time - start_time_ >= params_.trapped_window &&
      time - window_.front().time >= params_.trapped_window) {
    const double moved = (position - window_.front().position).norm();
    if (moved < params_.trapped_distance) fire(EventType::Trapped, moved);
  }

  // Capsized: tilted beyond the threshold about either axis.
  const double tilt = std::max(std::abs(roll), std::abs(pitch));
  if (tilt > params_.capsize_angle) fire(EventType::Capsized, tilt);

  return events;
}

}  // namespace husky_sim
