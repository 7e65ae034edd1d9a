// The heightfield terrain. One triangulation is shared by physics (Bullet's
// btHeightfieldTerrainShape, default edges), ray casting and height queries,
// so the robot, the sensors and the ground truth agree on where the ground is.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "husky_sim/world_spec.hpp"

namespace husky_sim {

struct Hill {
  Eigen::Vector2d centre;
  double height;  // m
  double radius;  // m, Gaussian s
};

class Terrain {
 public:
  // Samples the random hills of `spec` from `rng`.
  Terrain(const TerrainSpec& spec, Rng& rng);

  // Height of the ground surface at (x, y), m; clamped to the edge outside the terrain.
  double height(double x, double y) const;
  // Upward unit normal of the ground triangle under (x, y).
  Eigen::Vector3d normal(double x, double y) const;
  // Slope angle (rad) of the ground under (x, y).
  double slope(double x, double y) const;

  int samplesX() const { return nx_; }  // heightfield vertices along x
  int samplesY() const { return ny_; }
  double resolution() const { return resolution_; }
  Eigen::Vector2d origin() const { return origin_; }  // (x, y) of vertex (0, 0)
  // Vertex heights, row-major with x fastest: heights()[j * samplesX() + i].
  const std::vector<float>& heights() const { return heights_; }
  float minHeight() const { return min_height_; }
  float maxHeight() const { return max_height_; }
  const std::vector<Hill>& hills() const { return hills_; }
  const TerrainSpec& spec() const { return spec_; }

 private:
  float vertex(int i, int j) const { return heights_[j * nx_ + i]; }
  // Locates (x, y) in a cell: indices and local coordinates in [0, 1].
  void locate(double x, double y, int& i, int& j, double& u, double& v) const;

  TerrainSpec spec_;
  int nx_ = 0, ny_ = 0;
  double resolution_ = 0.5;
  Eigen::Vector2d origin_;
  std::vector<float> heights_;
  float min_height_ = 0.f, max_height_ = 0.f;
  std::vector<Hill> hills_;
};

}  // namespace husky_sim
