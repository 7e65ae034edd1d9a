// The costmap's parameters, and their table by YAML / rosparam name: the one table
// hip_costmap_node and the Python module (hip_costmap.param_names) read.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hip_costmap/cost_grid.hpp"
#include "hip_costmap/inflation.hpp"
#include "hip_grid/param_table.hpp"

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
  // With a grass classifier (setGrassClassifier): 1 keeps each cell's last verdict made
  // within the classifier's range, so grass it freed stays free for the cost-to-go once
  // the robot has moved on (a cell is judged again whenever it is back in range); 0:
  // cells out of range are obstacles, whatever was seen of them.
  double grass_memory = 0.0;
  // With a grass classifier: beyond grass_near_range m from the robot a cell is freed
  // only below grass_far_threshold (P(rigid)), not the classifier's threshold: the trees
  // free more rigid cells far away (they told them apart less well there), and the
  // cost-to-go reads a freed rigid part as a way through. 0: one threshold everywhere.
  double grass_near_range = 0.0;     // m
  double grass_far_threshold = 0.0;  // P(rigid)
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

// hip_costmap_node's own parameters (frames, topics, rates) with their defaults: the
// one table the node reads and the Python module lists (NODE_KEYS, node_defaults), so
// that the in-process evaluation refuses a key nobody reads, as the node warns of it.
struct CostmapNodeParams {
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string reset_topic = "/husky_sim/episode_start";  // "" none
  // The grass classifier's model file (grass_classifier.hpp; relative: to
  // $HIP_MODELS_DIR); "" none, the default: every band cell is an obstacle.
  std::string grass_model = "";
  double grass_threshold = -1.0;  // P(rigid) below which a cell is passable; < 0: the model's
  double tf_timeout = 0.5;        // s a cloud waits for its transform
  double reset_jump_speed = 5.0;  // m/s: a faster jump of the robot clears the map
  double publish_rate = 2.0;      // Hz of the grid and cost
  double marker_rate = 0.5;       // Hz of the occupied-voxel markers
};
const hip_grid::ParamTable<CostmapNodeParams>& nodeParamTable();

}  // namespace hip_costmap
