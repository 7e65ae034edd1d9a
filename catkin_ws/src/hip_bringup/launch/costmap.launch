<launch>
  <!-- The geometric cost: LiDAR clouds in, ~grid / ~cost / ~occupied_voxels out. -->
  <arg name="variant" default="" doc="'' (the default band), grass_lethal or grass_passable"/>
  <node pkg="hip_costmap" type="hip_costmap_node" name="hip_costmap" output="screen">
    <rosparam command="load" file="$(find hip_bringup)/config/hip_costmap.yaml"/>
    <rosparam if="$(eval variant != '')" command="load"
              file="$(find hip_bringup)/config/hip_costmap_$(arg variant).yaml"/>
  </node>
</launch>
