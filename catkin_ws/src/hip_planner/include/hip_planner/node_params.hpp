// hip_planner_node's own parameters (wiring and timing) with their defaults: the one
// table the node reads, and that the Python bindings list (NODE_KEYS), so that
// hip_planner.yaml's keys can be checked against the Navigator's and the node's.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hip_grid/param_table.hpp"

namespace hip_planner {

struct NodeParams {
  std::string odom_frame = "odom";
  std::string map_frame = "map";
  std::string library_file;  // the trajectory library (CSV); required
  std::string scoring_service = "/hip_scoring/score_trajectories";
  std::string bc_service = "/hip_control/predict_control";
  std::string cost_topic = "/hip_costmap/cost";
  std::string goal_topic = "/move_base_simple/goal";  // geometry_msgs/PoseStamped goals
  // The move_base_msgs/MoveBaseAction server's namespace, relative to the node's.
  std::string action_namespace = "move_base";
  std::string events_topic = "/husky_sim/collision_events";
  std::string global_map_topic = "/husky_sim/global_map";  // the Oracle's map
  std::string geofence_param = "geofence";  // names [x_min, x_max, y_min, y_max]; "" none
  // Names the simulator's frame rate (hold_frames count its frames); "" none.
  std::string frame_rate_param;
  double control_rate = 10.0;         // Hz of the PID and cmd_vel
  double learner_timeout = 0.5;       // s of simulated time a learner call may take
  double learner_wall_timeout = 3.0;  // s of wall time, however slow the clock
  double learner_wait = 60.0;         // wall s to wait for the learner at start
  double marker_height = 1.2;         // m above the ground of the library's markers
};

// Each key with the member it sets; goal_x, goal_y (a goal from the launch file, in
// the odom frame) are read by the node itself.
const hip_grid::ParamTable<NodeParams>& nodeParamTable();

}  // namespace hip_planner
