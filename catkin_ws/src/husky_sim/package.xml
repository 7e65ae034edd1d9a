<?xml version="1.0"?>
<package format="3">
  <name>husky_sim</name>
  <version>0.1.0</version>
  <description>A fast off-road Clearpath Husky simulator: Bullet physics on a heightfield, Embree ray-cast RGB-D camera and LiDAR, the paper's collision heuristics. A ROS-free core library, a ROS node and a Python module over the same core.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>hip_grid</depend>
  <depend>bullet</depend>
  <depend>libembree-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>hip_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>move_base_msgs</depend>  <!-- the planner's action goals restart the heuristics -->
  <depend>pybind11-dev</depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>gtest</test_depend>
</package>
