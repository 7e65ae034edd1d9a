<launch>
  <!-- The learned cost: serves /hip_scoring/score_trajectories. -->
  <arg name="model" default="$(optenv HIP_MODELS_DIR /nonexistent)/dim_rgbd.pt"
       doc="TorchScript Deep Imitative Model to score trajectories with"/>
  <node pkg="hip_learner_py" type="scoring_service_node" name="hip_scoring" output="screen">
    <rosparam command="load" file="$(find hip_bringup)/config/scoring_service.yaml"/>
    <param name="model_path" value="$(arg model)"/>
  </node>
</launch>
