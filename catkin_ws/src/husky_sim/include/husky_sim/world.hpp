// A world instance: the terrain and one seeded layout of the object classes of a
// WorldSpec, as primitives that physics, ray casting and ground truth all share.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "hip_grid/grid.hpp"
#include "husky_sim/terrain.hpp"
#include "husky_sim/world_spec.hpp"

namespace husky_sim {

// One placed part. Sizes in metres; `base` is the centre of its bottom.
struct Primitive {
  Shape shape = Shape::Cylinder;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  // world frame
  double yaw = 0.0;                                // rad about +z
  double radius = 0, length = 0, width = 0;  // radius: cylinder/sphere/cone; box: length x width
  double height = 0;                         // vertical extent (sphere: 2*radius unless set)
  int class_index = -1, part_index = -1, object_index = -1;
  bool rigid = false;  // part of a rigid class with `collides`: it stops the robot

  // Distance in the ground plane from p to the footprint's edge (negative inside).
  double footprintDistance(const Eigen::Vector2d& p) const;
  double footprintRadius() const;  // circumscribed
};

struct ObjectInstance {
  int class_index = -1;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  int first_primitive = 0, primitive_count = 0;
};

// A boolean grid over the terrain: 1 where a rigid part stands low enough to block the robot.
struct ObstacleMap : hip_grid::Grid<std::uint8_t> {
  bool at(const Eigen::Vector2d& p) const;  // false outside the map
};

class World {
 public:
  // Parts whose bottom is higher than this above the ground pass over the robot.
  static constexpr double kOverheadClearance = 0.6;  // m

  World(WorldSpec spec, std::uint64_t layout_seed);

  const WorldSpec& spec() const { return spec_; }
  std::uint64_t layoutSeed() const { return layout_seed_; }
  const Terrain& terrain() const { return terrain_; }
  const std::vector<ObjectInstance>& objects() const { return objects_; }
  const std::vector<Primitive>& primitives() const { return primitives_; }

  bool insideGeofence(const Eigen::Vector2d& p, double margin = 0.0) const;
  // Ground-plane distance from p to the nearest blocking rigid part (capped at `cap`).
  double rigidClearance(const Eigen::Vector2d& p, double cap = 10.0) const;
  // Max speed multiplier for a robot of `radius` at p: the lowest speed_factor of
  // the passable parts it overlaps.
  double speedFactor(const Eigen::Vector2d& p, double radius) const;
  // Label of the rigid object nearest to p within `radius`, empty if none.
  std::string rigidLabelNear(const Eigen::Vector2d& p, double radius) const;
  ObstacleMap obstacleMap(double resolution) const;
  // The Oracle's global map: obstacleMap with every cell whose centre lies outside the
  // geofence blocked too (what husky_sim_node publishes as ~global_map), and, for the
  // strong oracle, every cell whose ground (groundSlope) is steeper than max_slope_deg
  // (0: none).
  ObstacleMap globalMap(double resolution, double max_slope_deg = 0.0) const;
  // Rise per metre of the ground at p, across the Husky's length (central differences
  // 0.5 m either side along x and y): the tilt the robot would have there.
  double groundSlope(const Eigen::Vector2d& p) const;
  // A position inside the geofence at least `clearance` from rigid parts and on a
  // slope below `max_slope`; false if none was found in `tries` draws.
  bool sampleFreePosition(Rng& rng, double clearance, double max_slope, Eigen::Vector2d& out,
                          int tries = 2000) const;

 private:
  bool blocks(const Primitive& p) const;
  // Calls f on each primitive of `index` whose cells meet the square of half-side
  // `radius` around p, once each, in the order a cell-by-cell scan first meets it.
  template <typename F>
  void forPrimitivesNear(const std::vector<std::vector<int>>& index, const Eigen::Vector2d& p,
                         double radius, F&& f) const;

  WorldSpec spec_;
  std::uint64_t layout_seed_;
  Rng rng_;  // declared before terrain_: the terrain draws its hills from it
  Terrain terrain_;
  std::vector<ObjectInstance> objects_;
  std::vector<Primitive> primitives_;
  // Spatial index: primitives by grid cell of their footprint's bounding box, and
  // the same for the blocking ones only (what rigidClearance reads, once per frame).
  double index_cell_ = 2.0;
  int index_w_ = 0, index_h_ = 0;
  std::vector<std::vector<int>> index_, blocking_index_;
  struct CellSpan {
    int x0, x1, y0, y1;  // the index cells a primitive is listed in
  };
  std::vector<CellSpan> spans_;  // by primitive
};

}  // namespace husky_sim
