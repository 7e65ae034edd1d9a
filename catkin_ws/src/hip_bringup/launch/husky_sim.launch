<launch>
  <!-- The simulator alone: world, robot, sensors, tf, /clock. -->
  <arg name="world" default="in_distribution" doc="world file name in hip_bringup/worlds (without .yaml)"/>
  <arg name="layout_seed" default="0"/>
  <arg name="seed" default="0" doc="episode seed: start pose and odometry noise"/>
  <arg name="lockstep" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="oracle_max_slope" default="0" doc="degrees: ~global_map also blocks steeper ground (the strong oracle); 0: the paper's map"/>
  <arg name="robot_model" default="true" doc="the Husky URDF (hip_bringup/urdf/husky.urdf) on /robot_description through robot_state_publisher, which then publishes the sensor frames; false: the simulator does"/>

  <param if="$(arg robot_model)" name="robot_description" textfile="$(find hip_bringup)/urdf/husky.urdf"/>
  <node if="$(arg robot_model)" pkg="robot_state_publisher" type="robot_state_publisher"
        name="robot_state_publisher"/>

  <node pkg="husky_sim" type="husky_sim_node" name="husky_sim" output="screen" required="true">
    <rosparam command="load" file="$(find hip_bringup)/config/husky_sim.yaml"/>
    <param name="world_file" value="$(find hip_bringup)/worlds/$(arg world).yaml"/>
    <param name="layout_seed" value="$(arg layout_seed)"/>
    <param name="episode_seed" value="$(arg seed)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="global_map_max_slope" value="$(arg oracle_max_slope)"/>
    <param name="publish_sensor_frames" value="$(eval not robot_model)"/>
  </node>
</launch>
