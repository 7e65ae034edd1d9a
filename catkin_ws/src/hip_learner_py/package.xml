<?xml version="1.0"?>
<package format="3">
  <name>hip_learner_py</name>
  <version>0.1.0</version>
  <description>The learned half of HIP: self-supervised data collection, the Deep Imitative Model q(tau | o), behaviour cloning, the k-means trajectory library, TorchScript export, and the rospy service that scores trajectories.</description>
  <maintainer email="hip@example.org">HIP developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>rospy</depend>
  <depend>hip_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>message_filters</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>husky_sim</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>rostest</test_depend>
</package>
