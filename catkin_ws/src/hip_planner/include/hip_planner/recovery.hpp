// Recovery behaviours (ours; off in the paper's variant): what move_base's recoveries
// are to its local planners. When the robot stops making progress it backs up along
// the path it drove, marks the place it could not pass as blocked (a disc ahead of
// where it stalled, for the cost-to-go and the admissibility rule), and replans. The
// LiDAR cannot see low parts close to the robot (below its lowest beam), so a bush
// beside the start or a rock under the bumper stays unmapped while the robot pushes
// against it; backing up brings it into view and the disc keeps the plan off it.
// After max_attempts a further trigger fails the goal (Failure::NoProgress).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

#include "hip_planner/global_planner.hpp"
#include "hip_planner/pid_tracker.hpp"
#include "hip_planner/trajectory_library.hpp"

namespace hip_planner {

struct RecoveryParams {
  bool enabled = false;
  // Triggers: a net displacement below `distance` m over the last `window` s. A stall
  // comes before the stuck heuristic (4 s within 5 cm), and it is what a robot with
  // nothing it may drive does; no progress comes before trapped (3 m in 10 s).
  double stall_window = 2.5, stall_distance = 0.3;
  double progress_window = 6.0, progress_distance = 2.0;
  double backup_distance = 1.0;  // m back along the driven path
  double backup_speed = 0.5;     // m/s
  double backup_timeout = 3.0;   // s: an attempt that cannot back up so far ends then
  double blocked_radius = 0.5;   // m: the disc marked blocked
  double blocked_ahead = 0.8;    // m ahead of the robot's centre at the trigger, its centre
  int max_attempts = 3;          // per goal
  void validate() const;         // throws std::invalid_argument naming the field
};

struct BlockedDisc {
  Eigen::Vector2d centre;  // odom frame
  double radius;
};

class Recovery {
 public:
  explicit Recovery(const RecoveryParams& params = {});

  // A new goal at `time`: no attempts, no discs, the windows restart.
  void reset(double time);
  // Records the pose at `time` and says why a trigger fires now (empty: none). Each
  // window must span its whole length since the goal or the last attempt's end.
  std::string check(double time, const Pose2D& pose);
  // Starts an attempt: marks the disc ahead of `pose` and backs up.
  void begin(double time, const Pose2D& pose);
  // The reverse command while an attempt backs up; ends it (backingUp() false) once it
  // has backed up backup_distance, or at backup_timeout.
  Command command(double time, const Pose2D& pose);

  bool backingUp() const { return backing_up_; }
  int attempts() const { return attempts_; }
  const std::vector<BlockedDisc>& blocked() const { return blocked_; }
  // A copy of `grid` with the blocked discs' cells set (a grid in the odom frame).
  OccupancyGrid stamped(const OccupancyGrid& grid) const;
  const RecoveryParams& params() const { return params_; }

 private:
  struct Sample {
    double time;
    Eigen::Vector2d position;
  };
  // Net displacement over the last `window` s; negative while the samples span less.
  double displacement(double time, double window) const;

  RecoveryParams params_;
  std::deque<Sample> samples_;  // since the goal or the last attempt, newest last
  std::vector<BlockedDisc> blocked_;
  int attempts_ = 0;
  bool backing_up_ = false;
  double backup_start_time_ = 0;
  Eigen::Vector2d backup_start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d backup_target_ = Eigen::Vector2d::Zero();
};

}  // namespace hip_planner
