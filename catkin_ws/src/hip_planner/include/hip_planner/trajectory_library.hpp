// The trajectory library: K ego-centric candidate trajectories (k-means centroids
// of the training futures), read from the file hip_learner writes
// (models/trajectory_library.csv, format in hip_learner/library.py).
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

namespace hip_planner {

// A planar pose: x, y in metres, yaw in radians about +z (map or odom frame).
struct Pose2D {
  double x = 0, y = 0, yaw = 0;
};

// H positions, dt apart, the start (0, 0) implicit. The one trajectory type of the
// planner: in the robot frame in the library, in the world frame once placed.
struct Trajectory {
  std::vector<Eigen::Vector2d> positions;
  double dt = 0.2;  // s between positions

  // The same trajectory seen from the world: rotated by pose.yaw, moved to pose.
  Trajectory placedAt(const Pose2D& pose) const;
};

class LibraryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TrajectoryLibrary {
 public:
  // Reads the file; throws LibraryFileError naming the file and the line.
  static TrajectoryLibrary load(const std::string& path);
  explicit TrajectoryLibrary(std::vector<Trajectory> trajectories);

  std::size_t size() const { return trajectories_.size(); }
  int horizon() const { return horizon_; }
  const Trajectory& operator[](std::size_t k) const { return trajectories_[k]; }
  const std::vector<Trajectory>& trajectories() const { return trajectories_; }

 private:
  std::vector<Trajectory> trajectories_;
  int horizon_ = 0;
};

}  // namespace hip_planner
