// Recovery behaviours (ours; off in the paper's variant): what move_base's recoveries
// are to its local planners. Each attempt marks the place the robot could not pass as
// blocked (a disc towards where it was driving, for the cost-to-go and the
// admissibility rule) and replans; after a stall it first backs up along the path it
// drove. The LiDAR cannot see low parts close to the robot (below its lowest beam: a
// 0.4 m rock nearer than 1.3 m), so a rock beside the start stays unmapped while the
// robot pushes against it; backing up brings it into view and the disc keeps the plan
// off it. After no progress (dithering, not pushing) it does not back up: that would
// undo the progress it has. After max_attempts a further trigger fails the goal
// (Failure::NoProgress).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "hip_planner/global_planner.hpp"
#include "hip_planner/pid_tracker.hpp"
#include "hip_planner/trajectory_library.hpp"

namespace hip_planner {

struct RecoveryParams {
  bool enabled = false;
  // Triggers: a net displacement below `distance` m over the last `window` s. A stall
  // also needs the commands over its window to ask for stall_command m/s on average
  // (the robot drives against something, rather than turning on the spot): it comes
  // long before the stuck heuristic (4 s within 5 cm). No progress comes before
  // trapped (3 m in 10 s).
  double stall_window = 1.5, stall_distance = 0.2, stall_command = 0.2;
  double progress_window = 6.0, progress_distance = 2.0;
  double backup_distance = 0.8;  // m back along the driven path
  double backup_speed = 0.6;     // m/s
  double backup_timeout = 2.0;   // s: an attempt that cannot back up so far ends then
  double blocked_radius = 0.5;   // m: the disc marked blocked
  double blocked_ahead = 0.8;    // m from the robot's centre towards where it drove, its centre
  int max_attempts = 3;          // per goal
  // Boxed in (HIP only; 0: off): after boxed_replans replans in a row at which no
  // trajectory is clear of lethal cells, the least lethal passing boxed_min_lethal
  // positions or more, back out along the driven path instead of driving the least
  // lethal one, and mark the disc towards it; only once it has driven backup_distance
  // since the goal or the last attempt. Up to boxed_max_attempts a goal, apart
  // from max_attempts: once they are spent the robot drives the least lethal as before,
  // and being boxed in never fails a goal.
  int boxed_replans = 0;
  int boxed_min_lethal = 1;
  int boxed_max_attempts = 2;
  void validate() const;  // throws std::invalid_argument naming the field
};

// Why an attempt starts: a stall (drove against something: back up first) or no progress
// (dithering: backing up would undo progress); none while the robot gets on.
struct RecoveryTrigger {
  enum class Kind { None, Stalled, NoProgress } kind = Kind::None;
  std::string why;  // for the status, e.g. "stalled: 0.05 m in 1.5 s at 0.60 m/s commanded"
  explicit operator bool() const { return kind != Kind::None; }
};

struct BlockedDisc {
  Eigen::Vector2d centre;  // odom frame
  double radius;
};

class Recovery {
 public:
  explicit Recovery(const RecoveryParams& params = {});

  // A new goal: no attempts, no discs, the windows restart.
  void reset();
  // A reconfiguration (rqt_reconfigure): the goal's attempts and discs stay; switched
  // off, an attempt under way ends at once. Throws as the constructor does.
  void setParams(const RecoveryParams& params);
  // Records the pose at `time` and the forward speed commanded since the last check, and
  // says which trigger fires now, if any. Each window must span its whole length since
  // the goal or the last attempt's end.
  RecoveryTrigger check(double time, const Pose2D& pose, double commanded_speed);
  // Starts an attempt: marks the disc blocked_ahead from `pose` towards `towards` (where
  // the robot was driving; its heading when absent or too near) and, with `back_up`,
  // backs up (else the attempt is over at once and the windows restart).
  void begin(double time, const Pose2D& pose,
             const std::optional<Eigen::Vector2d>& towards = std::nullopt, bool back_up = true);
  // Called at each replan with the least lethal count of its library (0: a trajectory is
  // clear): whether a boxed-in attempt is due now (boxed_replans in a row, attempts left,
  // and backup_distance driven since the goal or the last attempt: a path to back along).
  bool boxedDue(int least_lethal);
  // Starts a boxed-in attempt: as begin() with backing up, but counted apart
  // (boxedAttempts(), not attempts()).
  void beginBoxed(double time, const Pose2D& pose, const std::optional<Eigen::Vector2d>& towards);
  // The reverse command while an attempt backs up; ends it (backingUp() false) once it
  // has backed up backup_distance, or at backup_timeout.
  Command command(double time, const Pose2D& pose);

  // What check() would say now, without recording the pose.
  RecoveryTrigger wouldTrigger(double time, const Pose2D& pose, double commanded_speed) const;
  bool backingUp() const { return backing_up_; }
  int attempts() const { return attempts_; }
  int boxedAttempts() const { return boxed_attempts_; }
  const std::vector<BlockedDisc>& blocked() const { return blocked_; }
  // A copy of `grid` with the blocked discs' cells set (a grid in the odom frame).
  OccupancyGrid stamped(const OccupancyGrid& grid) const;
  bool isBlocked(const Eigen::Vector2d& p) const;  // inside a blocked disc
  const RecoveryParams& params() const { return params_; }

 private:
  struct Sample {
    double time;
    Eigen::Vector2d position;
    double command;  // forward speed commanded since the previous sample, m/s
  };
  // Net displacement over the last `window` s; negative while the samples span less.
  double displacement(double time, double window) const;
  double meanCommand(double time, double window) const;  // over the same samples
  // begin()'s and beginBoxed()'s work: the disc, the back-up target, the windows.
  void start(double time, const Pose2D& pose, const std::optional<Eigen::Vector2d>& towards,
             bool back_up);

  RecoveryParams params_;
  std::deque<Sample> samples_;  // since the goal or the last attempt, newest last
  std::vector<BlockedDisc> blocked_;
  int attempts_ = 0;
  int boxed_attempts_ = 0;
  int boxed_run_ = 0;  // replans in a row boxed in, with boxed_min_lethal or more
  bool backing_up_ = false;
  double backup_start_time_ = 0;
  Eigen::Vector2d backup_start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d backup_target_ = Eigen::Vector2d::Zero();
};

}  // namespace hip_planner
