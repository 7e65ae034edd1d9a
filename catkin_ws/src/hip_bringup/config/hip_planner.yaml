# hip_planner/hip_planner_node. Paper eq. 1:
#   L = C_directive + (1 - phi) (-log q) + phi sum C_costmap
method: hip              # hip | costmap | learner | straight | random | bc | oracle
# where adaptive phi starts (below); the paper's phi* 0.75 is the paper variant's and the core's
# default (DEFAULT_PHI); 0.25 from 600 development pairs a world (docs/PLANNER.md, "Adaptive phi")
phi: 0.25                # costmap forces 1, learner 0
replan_rate: 1.0         # Hz (paper f_L)
control_rate: 10.0       # Hz of cmd_vel (in lockstep the simulator advances on it)
# Directive cost: delta when a trajectory ends outside a rectangle along the
# robot-to-goal axis, centred `offset` ahead (or at the goal when nearer), of
# `width` across and `length` along (paper: 2 m wide, 3 m ahead; the rest open).
directive_width: 4.0     # m (paper: 2; ours, docs/PLANNER.md)
directive_offset: 3.0    # m
directive_length: 3.0    # m: ends 1.5..4.5 m ahead count: 2 s at >= 0.75 m/s (see directive_cost.hpp)
directive_delta: 16.0    # cost outside (paper: open; ours: below phi x the costmap term)
directive_near_goal_radius: 1.0  # m: nearer than the offset, ends must lie this near the goal
directive_distance_weight: 16.0  # per m outside the region, on top of delta (ours: orders the
                                 # trajectories that all miss it; 0 gives the paper's flat delta)
learned_length_weight: 0.0   # nats per m of trajectory length added to log q (ours; 0: the paper's)
learned_cap: 64.0        # nats: -log q above it counts as it (ours); 0: no cap (the paper's)
# Geometry past the 2-s horizon (ours; Costmap and HIP): a cost-to-go to the goal through
# the cost grid's passable cells (hip_planner/cost_to_go.hpp, docs/PLANNER.md).
cost_to_go_lookahead: 4.5  # m along it the directive region aims at; 0: at the goal (the paper's)
cost_to_go_weight: 0.0     # per m of cost-to-go gained by a trajectory's end, times phi; 0: none
cost_to_go_blocked_cost: 4.0  # extra m per m through a cell the robot cannot enter; 0: never crossed
cost_to_go_inflation: 0.435  # m the lethal cells grow by for it: half the padded footprint's
                             # width (the costmap's inscribed radius is 0: the footprint holds the body)
cost_to_go_global: 0     # 1: over everything mapped since the goal, kept in the odom frame, not
                         # the 40 m window alone (hip_planner/global_lethal_layer.hpp); off: no
                         # measured effect on development layouts (docs/PLANNER.md)
cost_to_go_learned: 0    # 1 (HIP): cells the learner let a trajectory through are free for the
                         # cost-to-go until the goal ends (navigator.hpp; variant learned_ctg);
                         # off: no measured effect on development layouts (docs/PLANNER.md)
# m: a trajectory position costs the dearest cell under this footprint along its heading
# (ours), and the admissibility rule counts the positions where it touches a lethal cell:
# the A200's 0.99 x 0.67 m padded by 0.1 m a side (move_base's footprint_padding). The
# simulated body is 0.90 m across its wheel spheres, but covering it (1.19 x 1.00 m,
# hip_planner_body05.yaml, campaign v3's) cost goals on 300 development pairs a world
# (development_autumn_bisect.yaml, docs/PLANNER.md). 0 x 0: the cell under its centre
# (the paper's).
footprint_length: 1.19
footprint_width: 0.87
# Direction never buys a collision (ours; HIP only; 0: off, the paper's): a trajectory whose
# footprint touches lethal cells at more positions than the least any trajectory does (0
# while a clear one exists) is left out when the learner scores it below this quantile of
# its scores of those least-lethal ones (hybrid_planner.hpp). 1 (their maximum) since
# campaign v7: fewer mapped collisions, goals level, on development pairs (docs/PLANNER.md,
# "Two answers to the first causes"); 0.5 before it (hip_planner_quantile05.yaml).
admissible_quantile: 1.0
# Adaptive phi (ours; HIP only): phi rises linearly from `phi` at the learner's unfamiliarity
# unfamiliarity_low to phi_unfamiliar at unfamiliarity_high (hip_learner.familiarity: 1 = the
# training frames' 95th percentile; the scoring service reports it with each answer).
adaptive_phi: true         # shipped on since the appearance study (docs/PLANNER.md)
phi_unfamiliar: 1.0        # at 1 the learner has no say, in the sum nor in the rule: HIP plans as
                           # Costmap-only on the scenes it knows least (development_costmap_
                           # unfamiliar*.yaml; 0.95 until campaign v5)
unfamiliarity_low: 1.0
unfamiliarity_high: 2.0
# Recovery behaviours (ours; HIP, Costmap, Learner; hip_planner/recovery.hpp): when the robot
# stalls (drives against something) or makes no progress, it marks a disc towards where it
# was driving as lethal (cost-to-go and admissibility rule) and replans, after a stall first
# backing up along its driven path; after max_attempts a further trigger fails the goal with
# NO_PROGRESS. Shown in ~status and ~recovery (rviz).
recovery: true                 # false: off (the paper's variant; docs/PLANNER.md has the measurements)
recovery_stall_window: 1.5     # s: moved less than stall_distance over it while commanded
recovery_stall_distance: 0.2   # m   stall_command m/s on average: stalled (the stuck
recovery_stall_command: 0.2    # m/s heuristic: 4 s within 5 cm)
recovery_progress_window: 6.0  # s: moved less than progress_distance over it: no progress
recovery_progress_distance: 2.0  # m (the trapped heuristic: 3 m in 10 s)
recovery_backup_distance: 0.8  # m back along the driven path (a low rock at the bumper comes
                               # into the LiDAR's lowest beam)
recovery_backup_speed: 0.6     # m/s
recovery_backup_timeout: 2.0   # s: an attempt that cannot back up so far ends then
recovery_blocked_radius: 0.5   # m: the disc marked lethal
recovery_blocked_ahead: 0.8    # m from the robot's centre towards where it drove: the disc's centre
recovery_max_attempts: 3       # per goal
# Boxed in (HIP only, needs the admissibility rule): after recovery_boxed_replans replans in a
# row with no trajectory clear of lethal cells (the least lethal passing recovery_boxed_min_lethal
# positions or more), back out along the driven path as after a stall, instead of driving the
# least lethal; at most recovery_boxed_max_attempts a goal, apart from recovery_max_attempts,
# and never a failure. 0: off (hip_planner_boxed.yaml; docs/PLANNER.md has the measurements).
recovery_boxed_replans: 0
recovery_boxed_min_lethal: 1
recovery_boxed_max_attempts: 2
goal_radius: 1.0         # m: within it the goal is reached
time_limit: 120.0        # s from the goal to a TIMEOUT failure
max_goal_distance: 100.0 # m: a farther (or non-finite) goal fails at once as UNREACHABLE
costmap_timeout: 3.0     # s: an older cost grid is still used, and the status says it is stale
learner_timeout: 0.5     # s (ROS clock) to wait for the scoring service before planning costmap-only
learner_wall_timeout: 3.0  # s of wall time at most: in lockstep the ROS clock stands still while
                           # the planner waits, so only this ends the wait for a hung learner
learner_wait: 60.0       # s (wall) to wait for the learner's service at start (HIP, Learner, BC)
scoring_service: /hip_scoring/score_trajectories
bc_service: /hip_control/predict_control   # BC: hip_learner_py control_service_node
bc_rate: 5.0             # Hz: BC asks for a new control (the rate of its training data)
# Oracle: A* on the simulator's global obstacle map (rigid objects only, no slopes)
global_map_topic: /husky_sim/global_map
map_frame: map           # frame of the global map; tf map -> odom places it
oracle_inflation: 0.6    # m added to the obstacles: the Husky's half-diagonal, 0.6 m
oracle_speed: 1.0        # m/s along the path
cost_topic: /hip_costmap/cost
goal_topic: /move_base_simple/goal  # PoseStamped goals (rviz's 2D Nav Goal), any frame tf reaches
action_namespace: move_base  # move_base_msgs/MoveBaseAction server: <node's namespace>/move_base
events_topic: /husky_sim/collision_events
odom_frame: odom
marker_height: 1.2       # m above the odom plane for the ~library markers (clear of grass in rviz)
# PID position tracker (hip_planner/pid_tracker.hpp)
pid_lookahead: 0.4       # s ahead on the plan
max_speed: 1.0           # m/s the PID commands at most (the Husky's)
pid_kp_speed: 1.2
pid_kp_yaw: 2.5
pid_kd_yaw: 0.15
seed: 0                  # the Random baseline's
