# hip_learner_py/control_service_node: the Behaviour Cloning baseline.
# model_path: the TorchScript BC model; launch files pass an absolute one
# (see launch/learner.launch).
goal_distance: 2.0          # m: BC learned goals 2 s ahead; a farther goal keeps its
                            # direction at this distance (1 m/s for 2 s)
max_observation_age: 1.0    # s: a camera image older than odometry by more is refused
threads: 1                  # torch threads
