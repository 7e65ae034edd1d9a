// The paper's self-supervised collision heuristics (section IV, "Data collection"):
// stuck, trapped and capsized, detected from odometry and IMU alone.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

namespace husky_sim {

// Values match hip_msgs/CollisionEvent.type (and the planner's failure codes, where
// 5-7 are its own).
enum class EventType : int { Stuck = 1, Trapped = 2, Capsized = 3, Contact = 4, SimFault = 8 };

// The heuristics a real robot has (odometry and IMU); Contact is the simulator's
// ground truth, SimFault the simulator's own failure (see Simulator::step).
constexpr EventType kHeuristicEvents[] = {EventType::Stuck, EventType::Trapped,
                                          EventType::Capsized};
constexpr EventType kEventTypes[] = {EventType::Stuck, EventType::Trapped, EventType::Capsized,
                                     EventType::Contact, EventType::SimFault};

const char* toString(EventType type);

struct Event {
  EventType type;
  double time;               // s, simulation time at which the heuristic fired
  Eigen::Vector2d position;  // m, robot position in the map frame
  double value;              // the quantity that crossed its threshold (see CollisionEvent.msg)
  // Contact: the label of the touched part's class; SimFault: what went wrong
  // ("below_terrain", "non_finite_state"); others empty
  std::string label = {};
  int part = -1;  // Contact: the touched part's index in World::primitives(); others -1
};

struct CollisionHeuristicsParams {
  double stuck_time = 4.0;          // s stationary before "stuck"
  double stationary_radius = 0.05;  // m: moving less than this counts as stationary
  double trapped_window = 10.0;     // s
  double trapped_distance = 3.0;    // m: net displacement below this over the window is "trapped"
  // rad (~34 deg) of |roll| or |pitch|: beyond the slopes a Husky is rated to drive on,
  // treated as capsized (the paper's IMU heuristic)
  double capsize_angle = 0.6;

  // Throws std::invalid_argument naming the field when a value is impossible.
  void validate() const;
};

// Feed it the robot state at every simulator frame; it reports each event type at
// most once until reset(), as an episode ends on the first one. The simulator
// resets it at every episode start and every new goal, so each goal is judged on
// what the robot does for it alone (and a robot standing idle is not reported
// stuck every few seconds).
class CollisionHeuristics {
 public:
  explicit CollisionHeuristics(const CollisionHeuristicsParams& params = {});

  // Restarts every window at (time, position): nothing fires on evidence from before.
  void reset(double time, const Eigen::Vector2d& position);
  // Returns the events that fired at this update (usually none).
  std::vector<Event> update(double time, const Eigen::Vector2d& position, double roll,
                            double pitch);

  const CollisionHeuristicsParams& params() const { return params_; }

 private:
  struct Sample {
    double time;
    Eigen::Vector2d position;
  };

  CollisionHeuristicsParams params_;
  double start_time_ = 0.0;
  Sample anchor_{0.0, Eigen::Vector2d::Zero()};  // last place the robot was seen to move from
  std::deque<Sample> window_;                    // history covering the trapped window
  bool fired_[3] = {false, false, false};        // stuck, trapped, capsized
};

}  // namespace husky_sim
