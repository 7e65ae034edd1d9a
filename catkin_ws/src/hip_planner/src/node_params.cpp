#include "hip_planner/node_params.hpp"

namespace hip_planner {

const std::vector<std::pair<std::string, std::string NodeParams::*>>& nodeTextKeys() {
  static const std::vector<std::pair<std::string, std::string NodeParams::*>> keys = {
      {"odom_frame", &NodeParams::odom_frame},
      {"map_frame", &NodeParams::map_frame},
      {"library_file", &NodeParams::library_file},
      {"scoring_service", &NodeParams::scoring_service},
      {"bc_service", &NodeParams::bc_service},
      {"cost_topic", &NodeParams::cost_topic},
      {"events_topic", &NodeParams::events_topic},
      {"global_map_topic", &NodeParams::global_map_topic},
      {"geofence_param", &NodeParams::geofence_param},
      {"frame_rate_param", &NodeParams::frame_rate_param},
  };
  return keys;
}

const std::vector<std::pair<std::string, double NodeParams::*>>& nodeNumberKeys() {
  static const std::vector<std::pair<std::string, double NodeParams::*>> keys = {
      {"control_rate", &NodeParams::control_rate},
      {"learner_timeout", &NodeParams::learner_timeout},
      {"learner_wall_timeout", &NodeParams::learner_wall_timeout},
      {"learner_wait", &NodeParams::learner_wait},
      {"marker_height", &NodeParams::marker_height},
  };
  return keys;
}

const std::vector<std::string>& nodeParamNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& key : nodeTextKeys()) n.push_back(key.first);
    for (const auto& key : nodeNumberKeys()) n.push_back(key.first);
    n.insert(n.end(), {"goal_x", "goal_y"});
    return n;
  }();
  return names;
}

}  // namespace hip_planner
