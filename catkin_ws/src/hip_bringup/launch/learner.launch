<launch>
  <!-- The learned half: the imitative model's scoring service
       (/hip_scoring/score_trajectories) or, for method bc, the Behaviour Cloning
       baseline's control service (/hip_control/predict_control). -->
  <arg name="method" default="hip"
       doc="hip and learner start the scoring service, bc the control service, others neither"/>
  <arg name="model" default="$(optenv HIP_MODELS_DIR /nonexistent)/dim_rgbd.pt"
       doc="TorchScript Deep Imitative Model to score trajectories with"/>
  <arg name="bc_model" default="$(optenv HIP_MODELS_DIR /nonexistent)/bc_rgbd.pt"
       doc="TorchScript Behaviour Cloning model (method bc)"/>
  <node if="$(eval method in ('hip', 'learner'))" pkg="hip_learner_py" type="scoring_service_node"
        name="hip_scoring" output="screen">
    <rosparam command="load" file="$(find hip_bringup)/config/scoring_service.yaml"/>
    <param name="model_path" value="$(arg model)"/>
  </node>
  <node if="$(eval method == 'bc')" pkg="hip_learner_py" type="control_service_node"
        name="hip_control" output="screen">
    <rosparam command="load" file="$(find hip_bringup)/config/control_service.yaml"/>
    <param name="model_path" value="$(arg bc_model)"/>
  </node>
</launch>
