<launch>
  <!-- The stack on a real Husky, without the simulator: the robot's drivers provide
       odometry, a LiDAR cloud, an RGB-D camera and tf odom -> base_link; the sensor
       frames come from the Husky URDF (urdf:=false where the robot publishes its own);
       goals come from rviz's 2D Nav Goal (/move_base_simple/goal) or goal_x/goal_y.
       Defaults are the topics of a Clearpath Husky with a Velodyne VLP-16 and a
       RealSense D435 (aligned depth, 16UC1 millimetres, resized to the model's
       100x100; its field of view differs from the simulated camera's 100 degrees).
       There are no collision heuristics on the robot: the planner stops at the goal
       or at the time limit; keep the e-stop at hand. -->
  <arg name="method" default="hip" doc="hip | costmap | learner | straight | random | bc"/>
  <arg name="phi" default="" doc="eq. 1's phi; empty: hip_planner.yaml's"/>
  <arg name="model" default="$(optenv HIP_MODELS_DIR /nonexistent)/dim_rgbd.pt"/>
  <arg name="bc_model" default="$(optenv HIP_MODELS_DIR /nonexistent)/bc_rgbd.pt"/>
  <arg name="library" default="$(optenv HIP_MODELS_DIR /nonexistent)/trajectory_library.csv"/>
  <arg name="goal_x" default="" doc="a first goal in the odom frame; none: wait for rviz"/>
  <arg name="goal_y" default="0.0"/>
  <arg name="costmap_variant" default=""/>
  <arg name="planner_variant" default="" doc="hip_planner_NAME.yaml over hip_planner.yaml (paper: the paper's eq. 1)"/>
  <arg name="costmap_respawn_delay" default="5.0" doc="s before a dead costmap node restarts"/>
  <arg name="cmd_vel" default="/husky_velocity_controller/cmd_vel"/>
  <arg name="odom" default="/odometry/filtered"/>
  <arg name="cloud" default="/velodyne_points"/>
  <arg name="rgb" default="/camera/color/image_raw"/>
  <arg name="depth" default="/camera/aligned_depth_to_color/image_raw"/>
  <arg name="rviz" default="false"/>
  <arg name="urdf" default="true" doc="the Husky URDF (hip_bringup/urdf/husky.urdf) through robot_state_publisher, base_link -> sensors; false where the robot's bringup publishes its own robot_description"/>

  <param if="$(arg urdf)" name="robot_description" textfile="$(find hip_bringup)/urdf/husky.urdf"/>
  <node if="$(arg urdf)" pkg="robot_state_publisher" type="robot_state_publisher"
        name="robot_state_publisher"/>

  <group>
    <remap from="lidar/points" to="$(arg cloud)"/>
    <include file="$(find hip_bringup)/launch/costmap.launch">
      <arg name="variant" value="$(arg costmap_variant)"/>
      <arg name="respawn_delay" value="$(arg costmap_respawn_delay)"/>
    </include>
  </group>
  <group>
    <remap from="camera/rgb/image_raw" to="$(arg rgb)"/>
    <remap from="camera/depth/image_raw" to="$(arg depth)"/>
    <remap from="odom" to="$(arg odom)"/>
    <include file="$(find hip_bringup)/launch/learner.launch">
      <arg name="method" value="$(arg method)"/>
      <arg name="model" value="$(arg model)"/>
      <arg name="bc_model" value="$(arg bc_model)"/>
    </include>
  </group>
  <group>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
    <include file="$(find hip_bringup)/launch/planner.launch">
    <arg name="variant" value="$(arg planner_variant)"/>
      <arg name="method" value="$(arg method)"/>
      <arg name="phi" value="$(arg phi)"/>
      <arg name="library" value="$(arg library)"/>
      <arg name="goal_x" value="$(arg goal_x)"/>
      <arg name="goal_y" value="$(arg goal_y)"/>
    </include>
  </group>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find hip_bringup)/rviz/hip.rviz"/>
</launch>
