#include "hip_planner/methods.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hip_planner {

namespace {
const std::pair<const char*, Method> kNames[] = {
    {"hip", Method::Hip},           {"costmap", Method::Costmap}, {"learner", Method::Learner},
    {"straight", Method::Straight}, {"random", Method::Random},   {"bc", Method::Bc},
    {"oracle", Method::Oracle}};
}  // namespace

Method parseMethod(const std::string& name) {
  std::string known;
  for (const auto& [n, m] : kNames) {
    if (name == n) return m;
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  throw std::invalid_argument("method '" + name + "' is not one of " + known);
}

std::vector<std::string> methodNames() {
  std::vector<std::string> names;
  for (const auto& [n, m] : kNames) names.emplace_back(n);
  return names;
}

const char* toString(Method method) {
  for (const auto& [n, m] : kNames) {
    if (m == method) return n;
  }
  return "?";
}

double phiOf(Method method, double phi) {
  switch (method) {
    case Method::Costmap:
      return 1.0;
    case Method::Learner:
      return 0.0;
    default:
      return phi;
  }
}

bool scoresLibrary(Method m) {
  return m == Method::Hip || m == Method::Costmap || m == Method::Learner;
}
bool needsLearner(Method m) { return m == Method::Hip || m == Method::Learner; }

Trajectory straightPlan(const Pose2D& robot, const Eigen::Vector2d& goal, double speed, int horizon,
                        double dt) {
  const Eigen::Vector2d start(robot.x, robot.y);
  return polylinePlan(robot, {start, goal}, speed, horizon, dt);
}

Trajectory polylinePlan(const Pose2D& robot, const std::vector<Eigen::Vector2d>& waypoints,
                        double speed, int horizon, double dt) {
  std::vector<Eigen::Vector2d> legs{Eigen::Vector2d(robot.x, robot.y)};
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    if ((waypoints[k] - legs.back()).norm() > 1e-9) legs.push_back(waypoints[k]);
  }
  Trajectory plan;
  plan.dt = dt;
  std::size_t leg = 0;
  double along = 0;  // metres travelled on legs[leg] -> legs[leg + 1]
  for (int h = 1; h <= horizon; ++h) {
    double step = speed * dt;
    while (leg + 1 < legs.size()) {
      const double remaining = (legs[leg + 1] - legs[leg]).norm() - along;
      if (step <= remaining) {
        along += step;
        break;
      }
      step -= remaining;
      ++leg;
      along = 0;
    }
    if (leg + 1 < legs.size()) {
      const Eigen::Vector2d d = (legs[leg + 1] - legs[leg]).normalized();
      plan.positions.push_back(legs[leg] + along * d);
    } else {
      plan.positions.push_back(legs.back());
    }
  }
  return plan;
}

RandomDriver::RandomDriver(std::vector<double> speeds, std::vector<double> yaw_rates,
                           double hold_min, double hold_max, unsigned long seed)
    : speeds_(std::move(speeds)),
      yaw_rates_(std::move(yaw_rates)),
      hold_min_(hold_min),
      hold_max_(hold_max),
      rng_(seed) {
  if (speeds_.empty() || yaw_rates_.empty()) {
    throw std::invalid_argument("random driver: empty action space");
  }
  if (!(hold_min > 0 && hold_min <= hold_max)) {
    throw std::invalid_argument("random driver: need 0 < hold_min <= hold_max");
  }
}

Command RandomDriver::command(double time) {
  if (time >= until_) {
    std::uniform_int_distribution<std::size_t> v(0, speeds_.size() - 1),
        w(0, yaw_rates_.size() - 1);
    current_ = {speeds_[v(rng_)], yaw_rates_[w(rng_)]};
    until_ = time + std::uniform_real_distribution<double>(hold_min_, hold_max_)(rng_);
  }
  return current_;
}

}  // namespace hip_planner
