// One robot driving to one goal with one method: every decision hip_planner_node
// makes, without ROS, so that the node and the in-process evaluation
// (hip_planner._core) drive the same way. The caller brings time, pose and
// perception (costmap lookup, learner calls, the Oracle's map placement); the
// navigator replans when due, tracks the plan with the PID and ends the episode.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "hip_planner/cost_to_go.hpp"
#include "hip_planner/global_lethal_layer.hpp"
#include "hip_planner/global_planner.hpp"
#include "hip_planner/hybrid_planner.hpp"
#include "hip_planner/methods.hpp"
#include "hip_planner/pid_tracker.hpp"
#include "hip_planner/recovery.hpp"
#include "hip_planner/trajectory_library.hpp"

namespace hip_planner {

struct NavigatorParams {
  Method method = Method::Hip;
  HybridPlannerParams planner;
  PidParams pid;
  RecoveryParams recovery;  // library methods only (Hip, Costmap, Learner)
  // Costmap, HIP: the cost-to-go plans over everything mapped since the goal
  // (GlobalLethalLayer), not the costmap's rolling window alone (ours; false: the window).
  bool global_cost_to_go = false;
  // HIP: the learner has a say in the cost-to-go too (ours; false: the grid alone). The
  // cells under a trajectory through lethal cells that the learner likes at least as
  // much as the admissibility rule's reference (it would let it pass: tall grass, to
  // the learner) are free for the cost-to-go from the next replan to the goal's end.
  // The LiDAR marks grass lethal, so without it the region leads round a grass field
  // the learner would cross.
  bool learned_cost_to_go = false;
  double goal_radius = 1.0;   // m: within it the goal is reached
  double time_limit = 120.0;  // s from the goal to a Timeout failure
  // m: a goal farther from the robot is refused as Unreachable (a local planner with a
  // 2-s horizon and a 40 m costmap cannot be asked to drive a kilometre blind).
  double max_goal_distance = 100.0;
  // s: a cost grid older than this is still used, and the status says it is stale
  // (a dead or lagging costmap node must not go unnoticed).
  double costmap_timeout = 3.0;
  double replan_period = 1.0;     // s between replans (paper f_L = 1 Hz)
  double bc_period = 0.2;         // s between BC's controls (its data's 5 Hz)
  double straight_speed = 1.0;    // m/s along Straight's line
  double oracle_inflation = 0.6;  // m added to the global map's obstacles
  double oracle_speed = 1.0;      // m/s along the Oracle's path
  // Random: the discretised action space and how long an action is held.
  std::vector<double> speeds{0.25, 0.5, 0.75, 1.0}, yaw_rates{-1.5, -0.75, 0.0, 0.75, 1.5};
  double hold_min = 0.5, hold_max = 2.0;  // s
  unsigned long seed = 0;
  void validate() const;  // throws std::invalid_argument naming the field
};

// Codes as in hip_msgs/EpisodeStatus.
enum class EpisodeState : std::uint8_t { Idle = 0, Active = 1, Succeeded = 2, Failed = 3 };
enum class Failure : std::uint8_t {
  None = 0,
  Stuck = 1,  // the collision heuristics (hip_msgs/CollisionEvent codes)
  Trapped = 2,
  Capsized = 3,
  Contact = 4,
  Timeout = 5,
  Unreachable = 6,
  NoProgress = 7,  // recovery gave up: no progress after max_attempts recoveries
  SimFault = 8,    // the simulator lost the body (its CollisionEvent code too)
};
constexpr int kFailureCount = 9;  // codes 0 .. kFailureCount - 1
// Lower-case names ("succeeded", "trapped"): what status messages, the Python
// bindings and evaluation records call them.
const char* toString(EpisodeState state);
const char* toString(Failure failure);

// What the learner answered: a value, or nothing and why; how long the call took.
struct LearnerScores {
  std::optional<std::vector<double>> log_likelihoods;  // one per library trajectory
  double unfamiliarity = NAN;  // of the scene, to the learner (NaN: not measured)
  double image_age = NAN;      // s, of the camera image scored, at this planning step
  std::string note;            // what the learner said beside its scores (refused frames)
  std::string why;
  double call_ms = NAN;
};
struct LearnerControl {
  std::optional<Command> command;
  std::string why;
  double call_ms = NAN;
};

// What the robot perceives at one update; a method uses only its part.
// An axis-aligned area in the map frame the robot must stay in (the simulator's or
// a field's geofence): goals outside it are refused.
struct Geofence {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m, map frame
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max;
  }
};

struct Perception {
  CostmapLookup costmap;  // empty: no cost grid yet (every position costs 0)
  // The same grid's cells the robot's centre cannot enter (lethalCells of its C'),
  // odom frame: Costmap and HIP plan their cost-to-go on it; null: none known.
  std::shared_ptr<const OccupancyGrid> lethal;
  // s since the cost grid behind `costmap` was made (infinite: none has come yet).
  double costmap_age = 0.0;
  // What `costmap` gives a lethal cell (the CostGrid's max_cost, alpha): recovery's
  // blocked discs cost this in the trajectories' costmap term. NaN: unknown (the discs
  // then reach only the cost-to-go and the admissibility rule).
  double lethal_cost = NAN;
  // Hip, Learner: scores of the library in the robot frame.
  std::function<LearnerScores(const TrajectoryLibrary&)> score;
  // Bc: the control for a goal given in the robot frame.
  std::function<LearnerControl(const Eigen::Vector2d&)> control;
  // The map frame's pose of the odom frame (tf map -> odom): the Oracle plans with it
  // and a geofence is checked with it (needsMapFromOdom()); absent: not known yet.
  std::optional<Eigen::Isometry2d> map_from_odom;
};

struct NavigatorStatus {
  EpisodeState state = EpisodeState::Idle;
  Failure failure = Failure::None;
  std::string message;  // why it failed, or what degrades it now (learner, map)
  bool learner_available = true;
  std::uint32_t replans = 0;
  std::uint32_t recoveries = 0;  // recovery attempts begun for this goal
  bool recovering = false;       // an attempt is backing up now
  double elapsed = 0, path_length = 0, distance_to_goal = 0;
  double plan_cycle_ms = NAN, learner_call_ms = NAN;  // the last replan's
  double phi = NAN;            // in use (1 while the learner is away); NaN without eq. 1
  double unfamiliarity = NAN;  // the learner's, at the last replan (NaN: none)
  double image_age = NAN;      // s, of the image the learner scored at the last replan
  // Why the last goal offered since this one was refused (empty: none was): a refused
  // goal leaves the episode as it was.
  std::string goal_refused;
};

class Navigator {
 public:
  Navigator(const NavigatorParams& params, TrajectoryLibrary library);

  // A new goal in the odom frame at `time`: the episode restarts. A goal that is not
  // finite, or (at the next update) lies beyond max_goal_distance, fails at once
  // with Unreachable, the message saying why.
  void setGoal(const Eigen::Vector2d& goal, double time);
  // The Oracle's global obstacle grid, in the map frame (grown by oracle_inflation).
  void setGlobalMap(const OccupancyGrid& map);
  // Goals outside it fail with Unreachable (checked at the first update whose
  // Perception has map_from_odom); none: no such check.
  void setGeofence(const std::optional<Geofence>& geofence) { geofence_ = geofence; }
  // Whether the next update needs Perception::map_from_odom.
  bool needsMapFromOdom() const {
    return params_.method == Method::Oracle || (geofence_ && active() && !goal_checked_);
  }
  // One control step at `time` for the robot at `pose` (odom frame), `dt` after
  // the last: replans first when due, then the command (zero unless driving).
  Command update(double time, const Pose2D& pose, double dt, const Perception& perception);
  // Ends an active episode from outside (a collision heuristic fired).
  void fail(Failure failure, const std::string& why);
  // New parameters at run time (dynamic_reconfigure): validated as at construction
  // (throws std::invalid_argument naming the field, and nothing changes). The method
  // may change among the library methods (Hip, Costmap, Learner) only; the episode,
  // its plan and recovery's state go on, the next replan uses them.
  void reconfigure(const NavigatorParams& params);
  // Drops an active goal (its client cancelled it): Idle, `why` the message.
  void cancel(const std::string& why);
  // A goal that could not be taken (not finite, no transform): the episode goes on as
  // it was, and the status says why in goal_refused.
  void refuseGoal(const std::string& why) { status_.goal_refused = why; }

  bool active() const { return status_.state == EpisodeState::Active; }
  bool replanned() const { return replanned_; }  // during the last update
  // Whether an update at `time` replans, unless it ends the episode first: what the
  // perception a replan reads is needed for.
  bool replanDue(double time) const;
  // Whether an update at `time` from `pose` may replan: one is due, or a recovery attempt
  // begins or may end (both replan at once). Never false when it replans; true in a few
  // cases that end the goal instead. A harness that skips work no replan reads asks this.
  bool mayReplanAt(double time, const Pose2D& pose) const;
  const NavigatorStatus& status() const { return status_; }
  const Plan& lastPlan() const { return last_plan_; }  // library methods: every term
  // The cost-to-go of the last library replan (none: not used or no grid yet).
  const std::optional<CostToGo>& lastCostToGo() const { return last_cost_to_go_; }
  const Trajectory& plan() const { return plan_; }  // what the PID follows, odom frame
  const Eigen::Vector2d& goal() const { return goal_; }
  const TrajectoryLibrary& library() const { return library_; }
  const Recovery& recovery() const { return recovery_; }
  // learned_cost_to_go: how many cells the learner has freed for the cost-to-go.
  std::size_t learnedFreeCells() const { return learned_free_.size(); }
  const NavigatorParams& params() const { return params_; }

 private:
  void replan(double time, const Pose2D& pose, const Perception& perception);
  std::optional<Trajectory> oraclePlan(const Pose2D& pose, const Perception& perception);
  void finish(EpisodeState state, Failure failure, const std::string& why);
  // Recovery's part of an update: whether it drives now (then `command` is its).
  bool recover(double time, const Pose2D& pose, double commanded_speed, Command& command);
  // Where the robot was driving: the plan's first position blocked_ahead away, if any.
  std::optional<Eigen::Vector2d> drivingTowards(const Pose2D& pose) const;
  // Starts a boxed-in attempt (the replan found one due) and gives its first command.
  Command backOut(double time, const Pose2D& pose);

  NavigatorParams params_;
  TrajectoryLibrary library_;
  HybridPlanner planner_;
  PidTracker tracker_;
  Recovery recovery_;
  GlobalLethalLayer global_lethal_;  // global_cost_to_go: the inflated lethal cells mapped
  // learned_cost_to_go: the cells (odom lattice of the lethal grid's resolution) the
  // learner has let a trajectory through since the goal, and that resolution.
  std::unordered_set<std::uint64_t> learned_free_;
  double learned_resolution_ = 0;
  void rememberLearnedFree(const Pose2D& pose, const std::vector<double>& scores,
                           double resolution);
  std::shared_ptr<const OccupancyGrid> withLearnedFree(
      const std::shared_ptr<const OccupancyGrid>& grid) const;
  RandomDriver random_;
  std::optional<OccupancyGrid> global_map_;
  std::optional<Geofence> geofence_;
  bool goal_checked_ = false;  // against the geofence
  NavigatorStatus status_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  double goal_time_ = 0, last_replan_ = -1;
  std::optional<Pose2D> last_pose_;
  bool replanned_ = false;
  bool boxed_due_ = false;  // the last replan found a boxed-in attempt due
  Plan last_plan_;
  std::optional<CostToGo> last_cost_to_go_;
  Trajectory plan_;
  Command bc_command_;
  Command last_command_;  // the library methods' last, for recovery's stall trigger
};

}  // namespace hip_planner
