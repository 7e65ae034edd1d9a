<launch>
  <!-- The planner: odometry, cost grid and goals in, cmd_vel out. -->
  <arg name="method" default="hip"/>
  <arg name="phi" default="" doc="eq. 1's phi; empty: hip_planner.yaml's"/>
  <arg name="library" default="$(optenv HIP_MODELS_DIR /nonexistent)/trajectory_library.csv"/>
  <arg name="seed" default="0"/>
  <arg name="variant" default="" doc="'' (the defaults), or a hip_planner_NAME.yaml over them: paper, ..."/>
  <arg name="goal_x" default="" doc="a first goal in the odom frame; none: wait for one"/>
  <arg name="goal_y" default="0.0"/>
  <arg name="geofence_param" default="geofence"
       doc="names a [x_min, x_max, y_min, y_max] list (map frame): goals outside fail UNREACHABLE"/>
  <arg name="frame_rate_param" default=""
       doc="names the world's frame rate (Hz) that hold_frames count; none: 30 Hz"/>
  <!-- An unknown method stops roslaunch before anything starts (exit code 1): the
       error names unknown_method_expected_one_of_hip_costmap_learner_straight_random_bc_oracle. -->
  <arg name="known_methods" value="hip costmap learner straight random bc oracle"/>
  <arg name="checked_method" value="$(eval method if method in known_methods.split() else unknown_method_expected_one_of_hip_costmap_learner_straight_random_bc_oracle)"/>
  <node pkg="hip_planner" type="hip_planner_node" name="hip_planner" output="screen" required="true">
    <rosparam command="load" file="$(find hip_bringup)/config/hip_planner.yaml"/>
    <rosparam command="load" file="$(find hip_bringup)/config/action_space.yaml"/>
    <rosparam if="$(eval variant != '')" command="load"
              file="$(find hip_bringup)/config/hip_planner_$(arg variant).yaml"/>
    <param name="method" value="$(arg checked_method)"/>
    <param if="$(eval phi != '')" name="phi" value="$(arg phi)"/>
    <param name="library_file" value="$(arg library)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="geofence_param" value="$(arg geofence_param)"/>
    <param name="frame_rate_param" value="$(arg frame_rate_param)"/>
    <param if="$(eval goal_x != '')" name="goal_x" value="$(arg goal_x)"/>
    <param if="$(eval goal_x != '')" name="goal_y" value="$(arg goal_y)"/>
  </node>
</launch>
