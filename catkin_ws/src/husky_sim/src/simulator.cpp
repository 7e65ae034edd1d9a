#include "husky_sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace husky_sim {

std::optional<BodyFault> bodyFault(const RobotState& state, const Terrain& terrain,
                                   double fall_margin) {
  if (!state.pose.matrix().allFinite() || !state.linear_velocity.allFinite() ||
      !state.angular_velocity.allFinite()) {
    return BodyFault{"non_finite_state", 0.0};
  }
  const Eigen::Vector3d p = state.pose.translation();
  const double depth = terrain.height(p.x(), p.y()) - p.z();
  if (depth > fall_margin) return BodyFault{"below_terrain", depth};
  return std::nullopt;
}

Simulator::Simulator(WorldSpec spec, std::uint64_t layout_seed, const SimulatorOptions& options)
    : options_(options),
      world_(std::make_unique<World>(std::move(spec), layout_seed)),
      scene_(std::make_unique<RayScene>(*world_)),
      physics_(
          std::make_unique<Physics>(*world_, options.husky, world_->spec().sim.physics_rate_hz)),
      camera_(world_->spec().sim.camera),
      lidar_(world_->spec().sim.lidar),
      heuristics_(options.heuristics) {
  const SimSpec& sim = world_->spec().sim;
  frame_dt_ = 1.0 / sim.frame_rate_hz;
  substeps_ = static_cast<int>(std::lround(sim.physics_rate_hz / sim.frame_rate_hz));
  reset(0);
}

void Simulator::reset(std::uint64_t episode_seed) {
  Rng rng(episode_seed);
  Eigen::Vector2d start;
  if (!world_->sampleFreePosition(rng, options_.start_clearance, options_.start_max_slope, start)) {
    throw std::runtime_error("world " + world_->spec().name +
                             ": no free start position inside the geofence");
  }
  const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
  reset(start, yaw, episode_seed);
}

void Simulator::reset(const Eigen::Vector2d& position, double yaw, std::uint64_t episode_seed) {
  if (!position.allFinite() || !std::isfinite(yaw)) {
    throw std::invalid_argument("start pose (" + std::to_string(position.x()) + ", " +
                                std::to_string(position.y()) + ", " + std::to_string(yaw) +
                                ") is not finite");
  }
  physics_->reset(position, yaw);
  frame_ = 0;
  noise_rng_.seed(episode_seed ^ 0x9e3779b97f4a7c15ull);
  odometry_ = Odometry{};
  const RobotState s = physics_->state();
  imu_.orientation = Eigen::Quaterniond(s.pose.linear());
  imu_.angular_velocity.setZero();
  imu_.linear_acceleration = s.pose.linear().transpose() * Eigen::Vector3d(0, 0, 9.81);
  last_velocity_.setZero();
  touched_.clear();
  heuristics_.reset(0.0, s.pose.translation().head<2>());
  judging_ = true;
  start_position_ = position;
  start_yaw_ = yaw;
}

void Simulator::restartHeuristics() {
  heuristics_.reset(time(), physics_->state().pose.translation().head<2>());
  judging_ = true;
}

bool Simulator::due(double rate_hz) const {
  // A sensor at rate r fires on the frames where floor(t * r) advances.
  const double r = rate_hz * frame_dt_;
  return frame_ == 0 || std::floor(frame_ * r) != std::floor((frame_ - 1) * r);
}

FrameResult Simulator::step(double v, double w) {
  FrameResult result;
  std::vector<int> touched;
  for (int k = 0; k < substeps_; ++k) {
    physics_->step(v, w);
    for (int p : physics_->contacts()) {
      if (std::find(touched.begin(), touched.end(), p) == touched.end()) touched.push_back(p);
    }
  }
  ++frame_;
  const double t = time();
  RobotState s = physics_->state();
  if (const auto fault = bodyFault(s, world_->terrain(), options_.fall_margin)) {
    const Eigen::Vector2d lost = s.pose.translation().head<2>();
    // Where it was last sound may be where it started to fall: the start is not.
    physics_->reset(start_position_, start_yaw_);
    judging_ = false;
    result.events.push_back({EventType::SimFault, t, lost.allFinite() ? lost : start_position_,
                             fault->depth, fault->reason});
    touched.clear();
    s = physics_->state();
  }
  const Eigen::Vector2d xy = s.pose.translation().head<2>();

  // Wheel odometry: integrate the measured forward speed and yaw rate.
  const double scale_v =
      options_.odometry_noise > 0
          ? 1.0 + std::normal_distribution<double>(0, options_.odometry_noise)(noise_rng_)
          : 1.0;
  const double scale_w =
      options_.odometry_noise > 0
          ? 1.0 + std::normal_distribution<double>(0, options_.odometry_noise)(noise_rng_)
          : 1.0;
  odometry_.v = s.forward_speed * scale_v;
  odometry_.w = s.yaw_rate * scale_w;
  const double mid_yaw = odometry_.yaw + 0.5 * odometry_.w * frame_dt_;
  odometry_.x += odometry_.v * std::cos(mid_yaw) * frame_dt_;
  odometry_.y += odometry_.v * std::sin(mid_yaw) * frame_dt_;
  odometry_.yaw = std::remainder(odometry_.yaw + odometry_.w * frame_dt_, 2 * M_PI);

  // IMU: orientation, body rates, specific force.
  const Eigen::Matrix3d R = s.pose.linear();
  imu_.orientation = Eigen::Quaterniond(R);
  imu_.angular_velocity = R.transpose() * s.angular_velocity;
  const Eigen::Vector3d accel = (s.linear_velocity - last_velocity_) / frame_dt_;
  imu_.linear_acceleration = R.transpose() * (accel + Eigen::Vector3d(0, 0, 9.81));
  last_velocity_ = s.linear_velocity;

  if (judging_) result.events = heuristics_.update(t, xy, s.roll, s.pitch);
  // Ground truth: a Contact event when a rigid part is first touched.
  for (int p : touched) {
    if (std::find(touched_.begin(), touched_.end(), p) != touched_.end()) continue;
    const Primitive& prim = world_->primitives()[p];
    result.events.push_back(
        {EventType::Contact, t, xy, 0.0, world_->spec().classes[prim.class_index].label, p});
  }
  result.rigid_contacts = static_cast<int>(touched.size());
  touched_ = std::move(touched);

  const SimSpec& sim = world_->spec().sim;
  result.camera_due = due(sim.camera.rate_hz);
  result.lidar_due = due(sim.lidar.rate_hz);
  return result;
}

void Simulator::renderCamera(CameraFrame& out) const { renderCamera(physics_->state().pose, out); }

void Simulator::renderCamera(const Eigen::Isometry3d& base_pose, CameraFrame& out) const {
  camera_.render(*scene_, base_pose, out);
}

void Simulator::scanLidar(LidarScan& out) const { scanLidar(physics_->state().pose, out); }

void Simulator::scanLidar(const Eigen::Isometry3d& base_pose, LidarScan& out) const {
  lidar_.scan(*scene_, base_pose, out);
}

Eigen::Isometry3d Simulator::odomToBase() const {
  const RobotState s = state();
  Eigen::Isometry3d odom_base = Eigen::Isometry3d::Identity();
  odom_base.linear() = (Eigen::AngleAxisd(odometry_.yaw, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(s.pitch, Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(s.roll, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  odom_base.translation() = Eigen::Vector3d(odometry_.x, odometry_.y, s.pose.translation().z());
  return odom_base;
}

}  // namespace husky_sim
