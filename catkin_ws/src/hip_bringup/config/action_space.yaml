# The discretised action space of random driving: the data collector's (hip_learner
# collect) and the Random baseline's. An action is held ("sticky") for a number of
# simulator frames drawn uniformly from hold_frames.
speeds: [0.25, 0.5, 0.75, 1.0]          # m/s
yaw_rates: [-1.5, -0.75, 0.0, 0.75, 1.5]  # rad/s
hold_frames: [15, 60]                   # 0.5 to 2 s at 30 Hz
