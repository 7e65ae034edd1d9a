<launch>
  <!-- The geometric cost: LiDAR clouds in, ~grid / ~cost / ~occupied_voxels out. -->
  <arg name="variant" default="" doc="'' (the defaults), or a hip_costmap_NAME.yaml over them: paper, grass_lethal, grass_passable, ..."/>
  <!-- A costmap node that dies is started again after this many (wall) seconds; the
       planner goes on with its last grid meanwhile and says it is stale. -->
  <arg name="respawn_delay" default="5.0"/>
  <node pkg="hip_costmap" type="hip_costmap_node" name="hip_costmap" output="screen"
        respawn="true" respawn_delay="$(arg respawn_delay)">
    <rosparam command="load" file="$(find hip_bringup)/config/hip_costmap.yaml"/>
    <rosparam if="$(eval variant != '')" command="load"
              file="$(find hip_bringup)/config/hip_costmap_$(arg variant).yaml"/>
  </node>
</launch>
