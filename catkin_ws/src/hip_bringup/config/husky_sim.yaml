# husky_sim/husky_sim_node. The world file (and its default sensors) comes from
# the launch file's `world` argument; these are the node's own settings.
layout_seed: 0          # which seeded layout of the world's object classes
episode_seed: 0         # seeds the start pose (unless start_x/start_y/start_yaw are set)
odometry_noise: 0.0     # relative std of wheel odometry's v and w
lockstep: false         # true: time advances only as cmd_vel answers arrive
lockstep_frames: 3      # frames (at 30 Hz) each cmd_vel allows in lockstep mode: 10 Hz control
real_time_factor: 1.0   # free running: simulated seconds per wall second (0: as fast as possible)
cmd_vel_timeout: 0.5    # s of simulated time without cmd_vel before the robot is stopped
map_frame: map
odom_frame: odom
base_frame: base_link
camera_frame: camera_optical
lidar_frame: lidar
