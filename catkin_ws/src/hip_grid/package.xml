<?xml version="1.0"?>
<package format="3">
  <name>hip_grid</name>
  <version>0.1.0</version>
  <description>The one 2D grid of HIP: a row-major grid of cells over the ground plane and its cell/position arithmetic, shared by the simulator's obstacle map, the costmap's cost grid and the planner's occupancy grid. Header-only, ROS-free.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <test_depend>gtest</test_depend>
</package>
