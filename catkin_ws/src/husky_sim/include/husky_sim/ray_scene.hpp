// Ray casting against a World with Embree: the terrain and every part as
// triangle meshes, with ray masks so that a class can be hidden from one sensor.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "husky_sim/world.hpp"

namespace husky_sim {

constexpr unsigned kCameraMask = 1u;
constexpr unsigned kLidarMask = 2u;

struct Ray {
  Eigen::Vector3f origin;
  Eigen::Vector3f direction;  // unit length
};

struct RayHit {
  float distance = 0.f;  // m along the ray; +inf when nothing was hit within range
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  // unit, facing the ray origin
  int primitive = kMiss;  // index into World::primitives(), kTerrain or kMiss

  static constexpr int kTerrain = -1;
  static constexpr int kMiss = -2;
  bool hit() const { return primitive != kMiss; }
};

class RayScene {
 public:
  // Builds the Embree scene (single-threaded device) for `world`, which must outlive it.
  explicit RayScene(const World& world);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Casts every ray up to `max_range` metres against geometry visible under `mask`.
  void cast(const std::vector<Ray>& rays, unsigned mask, float max_range,
            std::vector<RayHit>& hits) const;
  RayHit cast(const Ray& ray, unsigned mask, float max_range) const;

  const World& world() const { return world_; }
  std::size_t triangleCount() const { return triangle_count_; }

 private:
  struct Impl;
  const World& world_;
  std::unique_ptr<Impl> impl_;
  std::size_t triangle_count_ = 0;
};

}  // namespace husky_sim
