// The trajectory library: K ego-centric candidate trajectories (k-means centroids
// of the training futures), read from the file hip_learner writes
// (models/trajectory_library.csv, format in hip_learner/library.py).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace hip_planner {

// A planar pose: x, y in metres, yaw in radians about +z (map or odom frame).
struct Pose2D {
  double x = 0, y = 0, yaw = 0;

  // The one world <-> robot-frame conversion of the planner (x ahead, y left).
  // A world-frame offset seen from the robot: rotated by -yaw.
  Eigen::Vector2d toRobot(const Eigen::Vector2d& offset) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {c * offset.x() + s * offset.y(), -s * offset.x() + c * offset.y()};
  }
  // A robot-frame point in the world: rotated by yaw, moved to (x, y).
  Eigen::Vector2d toWorld(const Eigen::Vector2d& p) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }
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
