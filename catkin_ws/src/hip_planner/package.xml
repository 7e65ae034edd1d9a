<?xml version="1.0"?>
<package format="3">
  <name>hip_planner</name>
  <version>0.1.0</version>
  <description>The hybrid imitative planner: places the K-trajectory library at the robot, scores it with the directive, learned and costmap costs (paper eq. 1), tracks the best with a PID, and the baselines under one interface. A ROS-free core library and a ROS node.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>hip_grid</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>hip_msgs</depend>
  <depend>hip_costmap</depend>
  <depend>pybind11-dev</depend>
  <test_depend>gtest</test_depend>
</package>
