<?xml version="1.0"?>
<package format="3">
  <name>hip_bringup</name>
  <version>0.1.0</version>
  <description>Launch files, rviz configuration, world files and one YAML parameter file per node for the HIP stack.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>hip_learner_py</exec_depend>
  <exec_depend>husky_sim</exec_depend>
  <exec_depend>hip_costmap</exec_depend>
  <exec_depend>hip_planner</exec_depend>
  <exec_depend>hip_eval</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>tf2_tools</exec_depend>  <!-- view_frames, tf echo: debugging tf on the robot -->
  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>actionlib</test_depend>  <!-- move_base_action.test: SimpleActionClient -->
  <test_depend>move_base_msgs</test_depend>
  <test_depend>dynamic_reconfigure</test_depend>  <!-- reconfigure.test: its client -->
</package>
