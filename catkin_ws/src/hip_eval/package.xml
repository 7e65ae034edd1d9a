<?xml version="1.0"?>
<package format="3">
  <name>hip_eval</name>
  <version>0.1.0</version>
  <description>Evaluation of HIP and its baselines: seeded episodes in-process and in lockstep over the same C++ cores and models as the ROS nodes (husky_sim, hip_costmap, hip_planner's Navigator, hip_learner), campaigns in parallel worker processes, and the results report.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>husky_sim</exec_depend>
  <exec_depend>hip_costmap</exec_depend>
  <exec_depend>hip_planner</exec_depend>
  <exec_depend>hip_learner_py</exec_depend>
  <!-- and, at run time, hip_bringup's worlds and config files (found by rospkg; not
       declared: hip_bringup's demo depends on this package) -->
</package>
