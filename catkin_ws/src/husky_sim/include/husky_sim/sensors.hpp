// Ray-cast sensors: a forward RGB-D camera and a spinning multi-beam LiDAR,
// mounted on the Husky's top plate (poses in base_link from the world's SimSpec).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "husky_sim/ray_scene.hpp"

namespace husky_sim {

struct CameraFrame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes per pixel (rgb8)
  std::vector<float> depth;       // m along the optical axis (32FC1); +inf: nothing within range
  std::vector<int> primitive;     // ground truth per pixel: World primitive, kTerrain or kMiss
};

class Camera {
 public:
  explicit Camera(const CameraSpec& spec);

  // Renders from a robot whose base_link is at `base_pose` in the world.
  void render(const RayScene& scene, const Eigen::Isometry3d& base_pose, CameraFrame& out) const;

  const CameraSpec& spec() const { return spec_; }
  // Pinhole intrinsics of the optical frame (x right, y down, z forward), pixels.
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return 0.5 * spec_.width; }
  double cy() const { return 0.5 * spec_.height; }
  // Pose of the optical frame in base_link.
  Eigen::Isometry3d opticalInBase() const { return optical_in_base_; }

 private:
  CameraSpec spec_;
  double fx_, fy_;
  Eigen::Isometry3d optical_in_base_;
  std::vector<Eigen::Vector3d> directions_;  // per pixel, unit, in base_link
  std::vector<float> axial_;                 // per pixel: cos of the angle to the optical axis
};

struct LidarScan {
  std::vector<Eigen::Vector3f> points;  // returns in the LiDAR frame (x forward, z up), m
  std::vector<int> primitive;           // ground truth per point: World primitive or kTerrain
  std::vector<std::uint16_t> ring;      // beam index, 0 = lowest
};

class Lidar {
 public:
  explicit Lidar(const LidarSpec& spec);

  void scan(const RayScene& scene, const Eigen::Isometry3d& base_pose, LidarScan& out) const;

  const LidarSpec& spec() const { return spec_; }
  // Pose of the LiDAR frame in base_link (a pure translation: the mount).
  Eigen::Isometry3d sensorInBase() const;

 private:
  LidarSpec spec_;
  std::vector<Eigen::Vector3d> directions_;  // unit, LiDAR frame, beam-major
};

// Colour of a hit as the camera sees it: albedo with its texture, sun and sky
// light, and haze with distance. Misses give the sky.
Eigen::Vector3f shade(const World& world, const Ray& ray, const RayHit& hit);

}  // namespace husky_sim
