# hip_learner_py/scoring_service_node (paper Table I for eta).
# model_path: the TorchScript Deep Imitative Model; relative paths are not
# resolved, so launch files pass an absolute one (see launch/learner.launch).
eta: 64.0   # sigma-induced upper bound of log q, nats; scores are clamped to it
max_observation_age: 1.0    # s: a camera image older than odometry by more is refused
threads: 1                  # torch threads
