// Bullet physics of a Clearpath Husky A200 on the world's heightfield among its
// rigid obstacles. Skid steer is modelled as a traction-limited velocity servo:
// each step the wheels may change the body's planar and yaw velocity only as
// far as ground friction allows, so the robot is stopped by rigid obstacles,
// stalls on slopes it cannot climb, and slides and tips under gravity.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "husky_sim/world.hpp"

namespace husky_sim {

// Clearpath Husky A200 figures from ROS noetic's husky_description.
struct HuskySpec {
  double length = 0.987, width = 0.571, height = 0.248;           // chassis box, m
  double wheelbase = 0.512, track = 0.571, wheel_radius = 0.165;  // m
  double ground_clearance = 0.13;  // m, chassis bottom above the ground
  double com_height = 0.1;       // m, centre of mass above the wheel axles (base_link), an estimate
  double mass = 46.0 + 4 * 2.6;  // kg
  double max_speed = 1.0, max_acceleration = 3.0;         // m/s, m/s^2
  double max_yaw_rate = 2.0, max_yaw_acceleration = 6.0;  // rad/s, rad/s^2
  double traction = 0.9;  // wheel-ground friction coefficient of the traction limit
};

struct RobotState {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();      // base_link in the world (map)
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   // world frame, m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // world frame, rad/s
  double roll = 0, pitch = 0, yaw = 0;                         // rad, ZYX Euler angles of pose
  double forward_speed = 0;                                    // m/s along base_link x
  double yaw_rate = 0;                                         // rad/s about base_link z
  bool on_ground = true;
};

class Physics {
 public:
  Physics(const World& world, const HuskySpec& husky, double rate_hz);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Rebuilds the dynamics world (so that a replay is bit-identical) and puts the
  // robot at rest on the ground at (x, y) facing `yaw`.
  void reset(const Eigen::Vector2d& position, double yaw);
  // One physics step of 1/rate_hz towards the commanded (v, w), within the limits.
  void step(double v_cmd, double w_cmd);

  RobotState state() const;
  // Primitives (World::primitives() indices) the body (chassis or a wheel) touched during
  // the last step.
  const std::vector<int>& contacts() const { return contacts_; }
  double dt() const { return dt_; }
  const HuskySpec& husky() const { return husky_; }

 private:
  struct Impl;
  const World& world_;
  HuskySpec husky_;
  double dt_;
  std::unique_ptr<Impl> impl_;
  double v_ = 0, w_ = 0;  // commands after the acceleration limits
  std::vector<int> contacts_;
};

}  // namespace husky_sim
