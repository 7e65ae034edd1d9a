// LiDAR clouds -> OctoMap -> robot-centred 2D traversability grid -> costmap_2d
// inflation -> the paper's normalised cost (section III, "Implementing geometric
// costmaps").
//
// Occupancy lives in an octomap::OcTree with the usual hit/miss log-odds. For
// speed the misses of a scan are applied only to voxels that are occupied now
// (found through a per-column bit mask of occupied heights), not to every voxel
// a ray crosses: free space never turns occupied by a miss, so the occupied set
// follows the full insertion's closely (bench: grid_agreement) at a fraction of
// its cost (bench: speedup_vs_octomap).
#pragma once

#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hip_costmap/cost_grid.hpp"
#include "hip_costmap/inflation.hpp"
#include "hip_costmap/voxel_store.hpp"

namespace hip_costmap {

struct CostmapParams {
  // OctoMap
  double resolution = 0.1;  // m, voxels and grid cells
  double max_range = 20.0;  // m; longer returns clear up to here and mark nothing
  double min_range = 0.3;   // m; nearer returns are dropped
  // m above base_link: rays clear voxels and mark cells observed only below this;
  // a ray far overhead says nothing about obstacles on the ground.
  double clearing_height = 2.5;
  double prob_hit = 0.7, prob_miss = 0.4;  // octomap_server defaults
  double clamp_min = 0.12, clamp_max = 0.97, occupancy_threshold = 0.5;
  // Robot footprint in base_link: returns inside this box are the robot itself.
  double footprint_x = 0.55, footprint_y = 0.35, footprint_z_min = -0.3, footprint_z_max = 1.0;
  // 2D grid, centred on the robot, world-aligned in the map's frame.
  double size = 40.0;              // m, side of the square grid
  double recenter_distance = 2.0;  // m the robot may move before the grid follows
  // Rolling window: at a recentring, once the octree holds twice the nodes it
  // kept at its last crop, it forgets voxels farther than size/2 + window_margin
  // from the grid centre (either axis), so memory and insert time stay bounded
  // on a long run; ground the robot comes back to is observed anew.
  double window_margin = 5.0;  // m
  // Memory budget: once the octree holds more nodes than this (inner and leaf,
  // ~55 bytes each), it keeps only the voxels nearest the robot, about half the
  // budget; grid cells beyond them read unknown until they are seen again. The
  // window above bounds the map by area; this bounds it by bytes, whatever the
  // LiDAR sees (a long drive can fill the whole window with ground).
  double max_octree_nodes = 200000;
  // Obstacles: occupied voxels whose height above the local ground lies in the band.
  double band_min = 0.25, band_max = 1.2;  // m
  double ground_window = 0.3;  // m, radius of the neighbourhood the ground is taken from
  // A column whose ground (above) is more than overhang_step above the lowest
  // level within overhang_window sees an overhang: the wider ground counts.
  double overhang_window = 1.0, overhang_step = 1.5;  // m
  // Slopes (ours, not the paper's): a cell whose local ground rises steeper than
  // max_slope degrees, measured across slope_baseline metres, is an obstacle too (the
  // Husky capsizes on the steep knolls, which no height band marks); 0: off.
  double max_slope = 0.0;       // degrees
  double slope_baseline = 1.0;  // m
  InflationParams inflation;
  NormalizationParams normalization;

  void validate() const;  // throws std::invalid_argument naming the field
};

// Parameters by their YAML / rosparam name (hip_bringup/config/hip_costmap*.yaml):
// the names are the fields above, inflation's and normalization's flattened
// (inscribed_radius, inflation_radius, cost_scaling_factor, alpha, temperature,
// unknown_value). Throws std::invalid_argument for a name it does not know.
void setParam(CostmapParams& params, const std::string& name, double value);
double getParam(const CostmapParams& params, const std::string& name);
const std::vector<std::string>& paramNames();

struct ScanStats {
  std::size_t points = 0;           // in the cloud
  std::size_t dropped_invalid = 0;  // NaN / inf
  std::size_t dropped_self = 0;     // inside the footprint
  std::size_t dropped_near = 0;     // closer than min_range
  std::size_t hits = 0;             // returns within max_range
  std::size_t cleared = 0;          // voxels a ray turned from occupied to free
};

class TraversabilityMap {
 public:
  explicit TraversabilityMap(const CostmapParams& params);
  ~TraversabilityMap();
  TraversabilityMap(TraversabilityMap&&) noexcept;
  TraversabilityMap& operator=(TraversabilityMap&&) noexcept;

  // Inserts one cloud given in the map's frame (odom), taken from `sensor_origin`
  // by a robot at `robot_pose` (base_link in the same frame).
  ScanStats insertScan(const std::vector<Eigen::Vector3f>& points,
                       const Eigen::Vector3d& sensor_origin, const Eigen::Isometry3d& robot_pose);
  // Recomputes the 2D layers around the robot: obstacles, C' with inflation, C.
  void updateGrid();
  // Forgets everything observed (a new episode: the odom frame has restarted).
  void clear();
  // Leaf voxels the octree holds now (the rolling window bounds it).
  std::size_t voxels() const { return voxels_.leaves(); }
  // Nodes of the octree, inner ones included: what max_octree_nodes bounds.
  std::size_t octreeNodes() const { return voxels_.nodes(); }
  // fn(centre) of every occupied voxel (odom frame), in no particular order.
  template <typename Fn>
  void forEachOccupied(Fn&& fn) const {
    const octomap::OcTree& t = *tree_;
    voxels_.forEach([&](std::uint64_t code, float log_odds) {
      if (log_odds < t.getOccupancyThresLog()) return;  // !isNodeOccupied()
      const octomap::OcTreeKey k = VoxelStore::keyOf(code);
      fn(Eigen::Vector3d(t.keyToCoord(k[0]), t.keyToCoord(k[1]), t.keyToCoord(k[2])));
    });
  }

  // The grid of the last updateGrid(): origin of cell (0, 0), size in cells.
  Eigen::Vector2d origin() const;
  double resolution() const { return params_.resolution; }
  int cells() const { return n_; }
  // 1 where an occupied voxel lies in the height band above the local ground.
  const std::vector<std::uint8_t>& obstacles() const { return obstacles_; }
  // costmap_2d values: 254 lethal, 253 inscribed, inflation, 0 free, 255 unknown.
  const std::vector<std::uint8_t>& raw() const { return raw_; }
  const CostGrid& cost() const { return cost_; }
  const CostmapParams& params() const { return params_; }

  // The obstacle layer the same rule gives for any octree (e.g. one built by plain
  // octomap insertion), on this map's current grid: for comparisons.
  std::vector<std::uint8_t> obstaclesOf(const octomap::OcTree& tree) const;

 private:
  using Bits = unsigned __int128;  // occupied heights of one column: bit l = level l
  static constexpr int kLevels = 128;

  void recenter(const Eigen::Vector3d& robot);
  void cropToWindow();
  // Keeps the nearest voxels within the node budget (see max_octree_nodes).
  void cropToBudget(const Eigen::Vector3d& robot);
  // Rebuilds the octree with only the leaves within `reach` of `centre` (either axis).
  void keepWithin(const Eigen::Vector3d& centre, double reach);
  // Columns and their top/bottom levels from the octree, on the current grid.
  void refreshColumns();
  std::unique_ptr<octomap::OcTree> makeTree() const;
  void fillColumns(const octomap::OcTree& tree, std::vector<Bits>& columns) const;
  // `lowest` and `top`: per cell (row-major) the lowest and highest occupied level.
  std::vector<std::uint8_t> obstaclesFrom(const std::vector<Bits>& columns,
                                          const std::vector<std::uint8_t>& lowest,
                                          const std::vector<std::uint8_t>& top) const;
  // Marks the cells of `ground` (levels, kEmptyColumn: none) steeper than max_slope.
  void markSlopes(const std::vector<std::uint8_t>& ground,
                  std::vector<std::uint8_t>& obstacles) const;
  // Index into columns_ of grid cell (i, j): 8x8 tiles, so that a ray's
  // consecutive cells share cache lines (the array is larger than L2).
  int tiled(int i, int j) const {
    return (((j >> 3) * tiles_ + (i >> 3)) << 6) | ((j & 7) << 3) | (i & 7);
  }
  // Grid cell and level of a voxel key; false outside the grid.
  bool cellOf(const octomap::OcTreeKey& key, int& i, int& j, int& level) const;
  void setBit(const octomap::OcTreeKey& key, bool occupied);
  // The octree's leaves (an octree that only converts keys and coordinates and holds
  // the probabilities: tree_).
  VoxelStore voxels_;
  // insertScan's working lists, kept from scan to scan so that a scan allocates
  // nothing once they have grown (traversability_map.cpp).
  struct ScanBuffers;
  std::unique_ptr<ScanBuffers> buffers_;

  CostmapParams params_;
  std::unique_ptr<octomap::OcTree> tree_;               // empty: keys, coordinates, probabilities
  static constexpr std::size_t kMinCropNodes = 100000;  // below this a crop is not worth it
  std::size_t kept_nodes_ = 0;                          // tree size after the last crop
  int n_ = 0;                                           // grid side in cells
  int tiles_ = 0;                                       // grid side in 8x8 tiles
  bool placed_ = false;
  std::array<int, 2> origin_key_{0, 0};  // octree key of cell (0, 0) along x, y
  int zbase_key_ = 0;                    // octree key of level 0
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  std::vector<Bits> columns_;  // tiled(i, j) order
  // Highest and lowest occupied level per column (kEmptyColumn if none),
  // row-major. A ray above the top (most rays over most ground) skips the
  // column without loading it; the ground estimate reads only the bottoms.
  static constexpr std::uint8_t kEmptyColumn = 255;
  std::vector<std::uint8_t> top_, bottom_;
  void markColumn(int i, int j);
  std::vector<std::uint8_t> known_, obstacles_, raw_;
  CostGrid cost_;
};

}  // namespace hip_costmap
