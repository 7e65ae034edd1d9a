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
#include <unordered_map>
#include <vector>

#include "hip_costmap/column_bits.hpp"
#include "hip_costmap/cost_grid.hpp"
#include "hip_costmap/costmap_params.hpp"
#include "hip_costmap/grass_classifier.hpp"
#include "hip_costmap/voxel_store.hpp"

namespace hip_costmap {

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
  // fn(centre, log_odds) of every voxel the map holds, occupied or not (a voxel once
  // hit and missed since keeps its lowered log-odds): what a cell's porosity reads.
  template <typename Fn>
  void forEachVoxel(Fn&& fn) const {
    const octomap::OcTree& t = *tree_;
    voxels_.forEach([&](std::uint64_t code, float log_odds) {
      const octomap::OcTreeKey k = VoxelStore::keyOf(code);
      fn(Eigen::Vector3d(t.keyToCoord(k[0]), t.keyToCoord(k[1]), t.keyToCoord(k[2])), log_odds);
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

  // With a classifier, the band's obstacle cells within its range of the robot that it
  // calls passable (tall grass) leave the obstacle layer at each updateGrid (slopes
  // stay); null: none do (the default).
  void setGrassClassifier(std::shared_ptr<const GrassClassifier> classifier);
  // 1 where the last updateGrid's classifier took a cell out of the obstacle layer.
  const std::vector<std::uint8_t>& passable() const { return passable_; }
  // The features (cell_features.hpp) of the last updateGrid's band obstacle cells
  // within `range` of the robot (its last scan's pose): their grid indices (j * n + i)
  // in `cells`, kCellFeatures values each in `features`. What the classifier reads.
  void cellFeatures(double range, std::vector<int>& cells, std::vector<float>& features) const;

  // The obstacle layer the same rule gives for any octree (e.g. one built by plain
  // octomap insertion), on this map's current grid: for comparisons.
  std::vector<std::uint8_t> obstaclesOf(const octomap::OcTree& tree) const;

 private:
  void recenter(const Eigen::Vector3d& robot);
  void cropToWindow();
  // Keeps the nearest voxels within the node budget (see max_octree_nodes).
  void cropToBudget(const Eigen::Vector3d& robot);
  // Rebuilds the octree with only the leaves within `reach` of `centre` (either axis).
  void keepWithin(const Eigen::Vector3d& centre, double reach);
  // Columns and their top/bottom levels from the octree, on the current grid.
  void refreshColumns();
  std::unique_ptr<octomap::OcTree> makeTree() const;
  void fillColumns(const octomap::OcTree& tree, std::vector<ColumnBits>& columns) const;
  // Index into columns_ of grid cell (i, j) (column_bits.hpp's tiles).
  int tiled(int i, int j) const { return tiledIndex(i, j, tiles_); }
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
  std::vector<ColumnBits> columns_;  // tiled(i, j) order
  // Highest and lowest occupied level per column (kNoLevel if none),
  // row-major. A ray above the top (most rays over most ground) skips the
  // column without loading it; the ground estimate reads only the bottoms.
  std::vector<std::uint8_t> top_, bottom_;
  void markColumn(int i, int j);
  std::vector<std::uint8_t> known_, obstacles_, raw_;
  // The last updateGrid's local ground levels and band obstacles (before the grass
  // classifier), and what the classifier took out.
  std::vector<std::uint8_t> ground_, band_, passable_;
  std::shared_ptr<const GrassClassifier> grass_;
  // grass_memory: each cell's last verdict within range (1 passable, 0 rigid), by its
  // absolute cell key (cellKey); cells the window leaves are forgotten.
  std::unordered_map<std::uint32_t, std::uint8_t> verdicts_;
  std::uint32_t cellKey(int i, int j) const;
  Eigen::Vector2d robot_xy_ = Eigen::Vector2d::Zero();  // the last scan's
  CostGrid cost_;
};

}  // namespace hip_costmap
