<?xml version="1.0"?>
<package format="3">
  <name>husky_sim</name>
  <version>0.1.0</version>
  <description>A fast off-road Clearpath Husky simulator: Bullet physics on a heightfield, Embree ray-cast RGB-D camera and LiDAR, the paper's collision heuristics. A ROS-free core library, a ROS node and a Python module over the same core.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>bullet</depend>
  <depend>libembree-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>hip_msgs</depend>
  <test_depend>gtest</test_depend>
</package>
