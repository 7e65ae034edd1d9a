#include "hip_costmap/costmap_params.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace hip_costmap {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("costmap parameters: " + what);
}

}  // namespace

void CostmapParams::validate() const {
  require(resolution > 0.0 && std::isfinite(resolution), "resolution must be positive");
  require(min_range >= 0.0 && max_range > min_range, "need 0 <= min_range < max_range");
  require(clearing_height > 0.0, "clearing_height must be positive");
  require(prob_hit > 0.5 && prob_hit < 1.0, "prob_hit must be in (0.5, 1)");
  require(prob_miss > 0.0 && prob_miss < 0.5, "prob_miss must be in (0, 0.5)");
  require(clamp_min > 0.0 && clamp_min < occupancy_threshold && occupancy_threshold < clamp_max &&
              clamp_max < 1.0,
          "need 0 < clamp_min < occupancy_threshold < clamp_max < 1");
  require(footprint_x >= 0 && footprint_y >= 0 && footprint_z_min <= footprint_z_max,
          "footprint box is empty or negative");
  require(size >= 4 * resolution && size / resolution <= 4000, "size must span 4..4000 cells");
  require(recenter_distance >= 0 && recenter_distance < size / 4,
          "recenter_distance must be in [0, size/4)");
  require(window_margin >= recenter_distance && std::isfinite(window_margin),
          "window_margin must be finite and at least recenter_distance");
  require(max_octree_nodes >= 1000 && std::isfinite(max_octree_nodes),
          "max_octree_nodes must be at least 1000");
  require(band_min >= 0 && band_min < band_max, "need 0 <= band_min < band_max");
  require(band_max < 0.5 * 128 * resolution, "band_max must be below 64 voxels");
  require(ground_window >= 0 && ground_window < size / 4, "ground_window must be in [0, size/4)");
  require(overhang_window >= ground_window && overhang_window < size / 4,
          "overhang_window must be in [ground_window, size/4)");
  require(overhang_step > band_max, "overhang_step must exceed band_max");
  require(max_slope >= 0 && max_slope < 90, "max_slope must be in [0, 90) degrees");
  require(grass_memory == 0 || grass_memory == 1, "grass_memory must be 0 or 1");
  require(grass_near_range >= 0 && std::isfinite(grass_near_range),
          "grass_near_range must be finite and >= 0");
  require(grass_far_threshold >= 0 && grass_far_threshold <= 1,
          "grass_far_threshold must be in [0, 1]");
  require(slope_baseline >= 2 * resolution && slope_baseline < size / 4,
          "slope_baseline must be in [2 * resolution, size/4)");
  inflation.validate();
  normalization.validate();
}

namespace {

// Every numeric parameter, by name: the one table the node and the Python module share.
std::vector<std::pair<std::string, double CostmapParams::*>> plainFields() {
  return {{"resolution", &CostmapParams::resolution},
          {"max_range", &CostmapParams::max_range},
          {"min_range", &CostmapParams::min_range},
          {"clearing_height", &CostmapParams::clearing_height},
          {"prob_hit", &CostmapParams::prob_hit},
          {"prob_miss", &CostmapParams::prob_miss},
          {"clamp_min", &CostmapParams::clamp_min},
          {"clamp_max", &CostmapParams::clamp_max},
          {"occupancy_threshold", &CostmapParams::occupancy_threshold},
          {"footprint_x", &CostmapParams::footprint_x},
          {"footprint_y", &CostmapParams::footprint_y},
          {"footprint_z_min", &CostmapParams::footprint_z_min},
          {"footprint_z_max", &CostmapParams::footprint_z_max},
          {"size", &CostmapParams::size},
          {"recenter_distance", &CostmapParams::recenter_distance},
          {"window_margin", &CostmapParams::window_margin},
          {"max_octree_nodes", &CostmapParams::max_octree_nodes},
          {"band_min", &CostmapParams::band_min},
          {"band_max", &CostmapParams::band_max},
          {"ground_window", &CostmapParams::ground_window},
          {"overhang_window", &CostmapParams::overhang_window},
          {"overhang_step", &CostmapParams::overhang_step},
          {"max_slope", &CostmapParams::max_slope},
          {"slope_baseline", &CostmapParams::slope_baseline},
          {"grass_memory", &CostmapParams::grass_memory},
          {"grass_near_range", &CostmapParams::grass_near_range},
          {"grass_far_threshold", &CostmapParams::grass_far_threshold}};
}

double* field(CostmapParams& p, const std::string& name) {
  for (const auto& [n, member] : plainFields()) {
    if (n == name) return &(p.*member);
  }
  if (name == "inscribed_radius") return &p.inflation.inscribed_radius;
  if (name == "inflation_radius") return &p.inflation.inflation_radius;
  if (name == "cost_scaling_factor") return &p.inflation.cost_scaling_factor;
  if (name == "alpha") return &p.normalization.alpha;
  if (name == "temperature") return &p.normalization.temperature;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& paramNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& f : plainFields()) n.push_back(f.first);
    for (const char* extra : {"inscribed_radius", "inflation_radius", "cost_scaling_factor",
                              "alpha", "temperature", "unknown_value", "grid_softmax"}) {
      n.emplace_back(extra);
    }
    return n;
  }();
  return names;
}

void setParam(CostmapParams& params, const std::string& name, double value) {
  if (name == "unknown_value") {
    params.normalization.unknown_value = static_cast<int>(std::lround(value));
    return;
  }
  if (name == "grid_softmax") {
    if (value != 0.0 && value != 1.0)
      throw std::invalid_argument("costmap parameters: grid_softmax must be 0 or 1");
    params.normalization.grid_softmax = value != 0.0;
    return;
  }
  double* f = field(params, name);
  if (!f) throw std::invalid_argument("costmap parameters: unknown parameter '" + name + "'");
  *f = value;
}

double getParam(const CostmapParams& params, const std::string& name) {
  if (name == "unknown_value") return params.normalization.unknown_value;
  if (name == "grid_softmax") return params.normalization.grid_softmax ? 1.0 : 0.0;
  const double* f = field(const_cast<CostmapParams&>(params), name);
  if (!f) throw std::invalid_argument("costmap parameters: unknown parameter '" + name + "'");
  return *f;
}

const hip_grid::ParamTable<CostmapNodeParams>& nodeParamTable() {
  static const hip_grid::ParamTable<CostmapNodeParams> table{
      {{"odom_frame", &CostmapNodeParams::odom_frame},
       {"base_frame", &CostmapNodeParams::base_frame},
       {"reset_topic", &CostmapNodeParams::reset_topic},
       {"grass_model", &CostmapNodeParams::grass_model}},
      {{"tf_timeout", &CostmapNodeParams::tf_timeout},
       {"reset_jump_speed", &CostmapNodeParams::reset_jump_speed},
       {"publish_rate", &CostmapNodeParams::publish_rate},
       {"marker_rate", &CostmapNodeParams::marker_rate},
       {"grass_threshold", &CostmapNodeParams::grass_threshold}},
      {}};
  return table;
}

}  // namespace hip_costmap
