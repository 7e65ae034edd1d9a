// Every method the stack can drive with, under one name (the `method` parameter),
// and the two baselines that need no perception: Straight and Random.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "hip_planner/pid_tracker.hpp"
#include "hip_planner/trajectory_library.hpp"

namespace hip_planner {

enum class Method {
  Hip,       // the hybrid criterion with phi (0.75)
  Costmap,   // phi = 1
  Learner,   // phi = 0
  Straight,  // the straight line to the goal, tracked by the PID
  Random,    // sticky uniform random actions from the discretised action space
  Bc,        // the behaviour-cloning model's control (served by hip_learner_py)
  Oracle,    // A* on the global obstacle map, tracked by the PID
};

// "hip", "costmap", "learner", "straight", "random", "bc", "oracle"; throws
// std::invalid_argument listing them for anything else.
Method parseMethod(const std::string& name);
const char* toString(Method method);
std::vector<std::string> methodNames();  // as above, in that order
// The phi of eq. 1 a library-scoring method uses (the parameter's for Hip).
double phiOf(Method method, double phi);
bool scoresLibrary(Method method);  // Hip, Costmap, Learner
bool needsLearner(Method method);   // Hip, Learner

// A plan of `horizon` positions `dt` apart along the straight line to the goal at
// `speed`, stopping at the goal.
Trajectory straightPlan(const Pose2D& robot, const Eigen::Vector2d& goal, double speed, int horizon,
                        double dt);

// The same along a polyline (the Oracle's global path): from the robot's position
// through waypoints[1..] (waypoints[0] is where the path starts, at the robot),
// stopping at the last. Empty waypoints: the robot stays where it is.
Trajectory polylinePlan(const Pose2D& robot, const std::vector<Eigen::Vector2d>& waypoints,
                        double speed, int horizon, double dt);

// Sticky random driving: a uniformly drawn (v, w) of the action space, held for a
// uniformly drawn duration, as the data collector drives (but uniform over yaw).
class RandomDriver {
 public:
  RandomDriver(std::vector<double> speeds, std::vector<double> yaw_rates, double hold_min,
               double hold_max, unsigned long seed);
  Command command(double time);

 private:
  std::vector<double> speeds_, yaw_rates_;
  double hold_min_, hold_max_;
  std::mt19937_64 rng_;
  Command current_;
  double until_ = -1.0;
};

}  // namespace hip_planner
