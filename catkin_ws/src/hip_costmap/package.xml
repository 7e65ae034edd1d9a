<?xml version="1.0"?>
<package format="3">
  <name>hip_costmap</name>
  <version>0.1.0</version>
  <description>The geometric half of HIP: LiDAR clouds into an OctoMap, a 2D traversability grid with costmap_2d-style inflation, and the paper's normalised cost C_costmap. A ROS-free core library and a ROS node.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>hip_grid</depend>
  <depend>octomap</depend>
  <depend>pybind11-dev</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>hip_msgs</depend>
  <depend>diagnostic_updater</depend>
  <test_depend>gtest</test_depend>
</package>
