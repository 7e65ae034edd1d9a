<launch>
  <!-- The whole stack in simulation: husky_sim, hip_costmap, the scoring service
       and hip_planner, on simulated time. A goal comes from goal_x/goal_y (odom
       frame, which starts at the robot) or from rviz's 2D Nav Goal. -->
  <arg name="world" default="in_distribution"/>
  <arg name="layout_seed" default="100" doc="evaluation layouts are >= 100"/>
  <arg name="seed" default="0" doc="episode seed: start pose"/>
  <arg name="method" default="hip"/>
  <arg name="phi" default="" doc="eq. 1's phi; empty: hip_planner.yaml's"/>
  <arg name="model" default="$(optenv HIP_MODELS_DIR /nonexistent)/dim_rgbd.pt"/>
  <arg name="bc_model" default="$(optenv HIP_MODELS_DIR /nonexistent)/bc_rgbd.pt"/>
  <arg name="library" default="$(optenv HIP_MODELS_DIR /nonexistent)/trajectory_library.csv"/>
  <arg name="goal_x" default="" doc="goal in the odom frame (the start is its origin, x ahead)"/>
  <arg name="goal_y" default="0.0"/>
  <arg name="costmap_variant" default=""/>
  <arg name="planner_variant" default="" doc="hip_planner_NAME.yaml over hip_planner.yaml (paper: the paper's eq. 1)"/>
  <arg name="costmap_respawn_delay" default="5.0" doc="s before a dead costmap node restarts"/>
  <arg name="lockstep" default="true"/>
  <arg name="rviz" default="false"/>
  <arg name="headless" default="true" doc="false: rviz unless rviz is set otherwise"/>
  <arg name="oracle_max_slope" default="0" doc="degrees: the oracle's map also blocks steeper ground (the strong oracle); 0: the paper's"/>

  <param name="/use_sim_time" value="true"/>
  <include file="$(find hip_bringup)/launch/husky_sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="layout_seed" value="$(arg layout_seed)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="oracle_max_slope" value="$(arg oracle_max_slope)"/>
  </include>
  <include file="$(find hip_bringup)/launch/costmap.launch">
    <arg name="variant" value="$(arg costmap_variant)"/>
    <arg name="respawn_delay" value="$(arg costmap_respawn_delay)"/>
  </include>
  <include file="$(find hip_bringup)/launch/learner.launch">
    <arg name="method" value="$(arg method)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="bc_model" value="$(arg bc_model)"/>
  </include>
  <include file="$(find hip_bringup)/launch/planner.launch">
    <arg name="variant" value="$(arg planner_variant)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="phi" value="$(arg phi)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="library" value="$(arg library)"/>
    <arg name="goal_x" value="$(arg goal_x)"/>
    <arg name="goal_y" value="$(arg goal_y)"/>
    <arg name="geofence_param" value="/husky_sim/geofence"/>
    <arg name="frame_rate_param" value="/husky_sim/frame_rate_hz"/>
  </include>
  <node if="$(eval rviz or not headless)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find hip_bringup)/rviz/hip.rviz"/>
</launch>
