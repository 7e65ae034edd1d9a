// The simulator: one World, its Bullet physics, Embree sensors, the collision
// heuristics and noisy wheel odometry, advanced frame by frame. The ROS node and
// the Python module both drive this class; neither adds behaviour of its own.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "husky_sim/collision_heuristics.hpp"
#include "husky_sim/physics.hpp"
#include "husky_sim/ray_scene.hpp"
#include "husky_sim/sensors.hpp"
#include "husky_sim/world.hpp"

namespace husky_sim {

struct SimulatorOptions {
  HuskySpec husky;
  CollisionHeuristicsParams heuristics;
  double odometry_noise = 0.0;   // relative std of wheel odometry's v and w (0: exact)
  double start_clearance = 1.0;  // m from rigid parts for random starts
  double start_max_slope = 0.3;  // rad, for random starts
  // m: base_link this far below the terrain surface under it has fallen through
  // (it rides 0.165 m above the ground; a capsized body lies at about 0)
  double fall_margin = 1.0;
};

// What is physically impossible about a body state, if anything: "non_finite_state"
// (Bullet diverged) or "below_terrain" (base_link more than `fall_margin` under the
// surface beneath it: tunnelled through the heightfield or off its edge).
struct BodyFault {
  std::string reason;
  double depth = 0;  // m below the surface (0 for a non-finite state)
};
std::optional<BodyFault> bodyFault(const RobotState& state, const Terrain& terrain,
                                   double fall_margin);

// What one simulator frame produced besides the new state.
struct FrameResult {
  std::vector<Event> events;  // heuristics and ground-truth contact (Contact: value 0)
  // Rigid parts the robot touched during this frame (ground truth; a Contact event
  // fires only when a touch begins, this counts every frame it lasts).
  int rigid_contacts = 0;
  bool camera_due = false;  // a camera frame falls on this frame (by the camera rate)
  bool lidar_due = false;   // a LiDAR scan falls on this frame
};

// Wheel odometry pose in the odom frame (planar, starts at the origin at reset).
struct Odometry {
  double x = 0, y = 0, yaw = 0;  // m, rad
  double v = 0, w = 0;           // measured forward speed and yaw rate
};

struct ImuReading {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // base_link in the world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // rad/s, base_link frame
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();  // m/s^2 incl. gravity, base_link
};

class Simulator {
 public:
  Simulator(WorldSpec spec, std::uint64_t layout_seed, const SimulatorOptions& options = {});

  // A start at a random free position and heading drawn from `episode_seed`.
  // Throws std::runtime_error when the geofence has no free position.
  void reset(std::uint64_t episode_seed);
  // A start at a given position and heading (odometry noise seeded by `episode_seed`).
  // Throws std::invalid_argument when the pose is not finite.
  void reset(const Eigen::Vector2d& position, double yaw, std::uint64_t episode_seed = 0);

  // Restarts the collision heuristics' windows here and now (a new goal): what the
  // robot did before cannot make it stuck or trapped afterwards.
  void restartHeuristics();
  // Stops the collision heuristics (stuck, trapped, capsized) until the next
  // restartHeuristics() or reset: an episode that has ended is not judged any more.
  // Contacts, ground truth rather than a judgement, are still reported.
  void stopHeuristics() { judging_ = false; }
  bool judging() const { return judging_; }

  // Advances one frame (1/frame_rate_hz s) under the command (v m/s, w rad/s).
  // A body that physics lost (bodyFault) is put back, at rest, at the episode's start
  // pose; the frame reports a SimFault event (where it was lost) and judging stops, as
  // the episode has failed.
  FrameResult step(double v, double w);

  double time() const { return frame_ * frame_dt_; }
  std::uint64_t frame() const { return frame_; }
  double frameDt() const { return frame_dt_; }
  RobotState state() const { return physics_->state(); }
  Odometry odometry() const { return odometry_; }
  // tf's odom -> base_link: wheel odometry in the plane, height and tilt of the true
  // pose (as an IMU-aided estimator gives them). map -> odom closes the loop to the
  // true pose: state().pose == mapToOdom() * odomToBase().
  Eigen::Isometry3d odomToBase() const;
  Eigen::Isometry3d mapToOdom() const { return state().pose * odomToBase().inverse(); }
  ImuReading imu() const { return imu_; }

  void renderCamera(CameraFrame& out) const;
  // The camera as it would see the world from `base_pose` (the pose of base_link at
  // some earlier frame): rendering depends on nothing else, so a frame can be rendered
  // later, when it is read, than the frame it is due at.
  void renderCamera(const Eigen::Isometry3d& base_pose, CameraFrame& out) const;
  void scanLidar(LidarScan& out) const;
  // The LiDAR's scan from `base_pose`, as renderCamera's: a scan too can be taken later.
  void scanLidar(const Eigen::Isometry3d& base_pose, LidarScan& out) const;

  const World& world() const { return *world_; }
  const RayScene& scene() const { return *scene_; }
  const Camera& camera() const { return camera_; }
  const Lidar& lidar() const { return lidar_; }
  const SimulatorOptions& options() const { return options_; }

 private:
  bool due(double rate_hz) const;

  SimulatorOptions options_;
  std::unique_ptr<World> world_;
  std::unique_ptr<RayScene> scene_;
  std::unique_ptr<Physics> physics_;
  Camera camera_;
  Lidar lidar_;
  CollisionHeuristics heuristics_;
  bool judging_ = true;  // see stopHeuristics()
  int substeps_ = 4;
  double frame_dt_ = 1.0 / 30.0;
  std::uint64_t frame_ = 0;
  Rng noise_rng_;
  Odometry odometry_;
  ImuReading imu_;
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();
  std::vector<int> touched_;  // primitives in contact at the previous frame
  Eigen::Vector2d start_position_ = Eigen::Vector2d::Zero();  // the episode's start pose
  double start_yaw_ = 0;
};

}  // namespace husky_sim
