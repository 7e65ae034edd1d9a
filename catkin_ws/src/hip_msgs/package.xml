<?xml version="1.0"?>
<package format="3">
  <name>hip_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services shared by the HIP (Hybrid Imitative Planning) nodes: trajectory scoring by the learned density, cost grids, collision events and episode/planner status.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
</package>
