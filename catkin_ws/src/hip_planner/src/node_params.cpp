#include "hip_planner/node_params.hpp"

namespace hip_planner {

const hip_grid::ParamTable<NodeParams>& nodeParamTable() {
  static const hip_grid::ParamTable<NodeParams> table{
      {{"odom_frame", &NodeParams::odom_frame},
       {"map_frame", &NodeParams::map_frame},
       {"library_file", &NodeParams::library_file},
       {"scoring_service", &NodeParams::scoring_service},
       {"bc_service", &NodeParams::bc_service},
       {"cost_topic", &NodeParams::cost_topic},
       {"goal_topic", &NodeParams::goal_topic},
       {"action_namespace", &NodeParams::action_namespace},
       {"events_topic", &NodeParams::events_topic},
       {"global_map_topic", &NodeParams::global_map_topic},
       {"geofence_param", &NodeParams::geofence_param},
       {"frame_rate_param", &NodeParams::frame_rate_param}},
      {{"control_rate", &NodeParams::control_rate},
       {"learner_timeout", &NodeParams::learner_timeout},
       {"learner_wall_timeout", &NodeParams::learner_wall_timeout},
       {"learner_wait", &NodeParams::learner_wait},
       {"marker_height", &NodeParams::marker_height}},
      // A goal from the launch file, in the odom frame.
      {"goal_x", "goal_y"}};
  return table;
}

}  // namespace hip_planner
