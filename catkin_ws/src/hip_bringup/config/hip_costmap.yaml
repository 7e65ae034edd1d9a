# hip_costmap/hip_costmap_node: the Costmap baseline's and HIP's geometric cost.
# Every key is a hip_costmap::CostmapParams field (see traversability_map.hpp);
# unknown keys are reported by the node and refused by the Python module.

# OctoMap (octomap_server's probabilities)
resolution: 0.1          # m, voxels and grid cells
max_range: 20.0          # m; longer returns clear space up to here
min_range: 0.3           # m
prob_hit: 0.7
prob_miss: 0.4
clamp_min: 0.12
clamp_max: 0.97
occupancy_threshold: 0.5
# The robot's own box in base_link: returns inside are dropped
footprint_x: 0.55
footprint_y: 0.35
footprint_z_min: -0.3
footprint_z_max: 1.0
# Robot-centred grid
size: 40.0               # m
recenter_distance: 2.0   # m
window_margin: 5.0       # m: the octree forgets voxels farther than size/2 + this from the grid centre
max_octree_nodes: 200000 # memory budget (~55 B a node): past it the octree keeps the nearest voxels
# Obstacles: occupied voxels this high above the local ground (lowest voxel within
# ground_window). The band that grass falls in is the paper's dilemma: see
# hip_costmap_grass_lethal.yaml and hip_costmap_grass_passable.yaml. From 0.15 m (just
# above the Husky's 0.13 m ground clearance) it marks rocks to their rims, bushes and
# tall grass alike: geometry cannot tell grass from a bush, the learned term can
# (development_rocks.jsonl, docs/RESULTS.md item 11). 1.0 m, the best balanced
# accuracy in bench/results/costmap_band_sweep.json, marks only trunks and walls
# (variant paper: the configuration of the sparse campaign).
band_min: 0.15
band_max: 1.2
ground_window: 0.3
overhang_window: 1.0     # m: a column whose ground is overhang_step above the lowest level
overhang_step: 1.5       # within this window sees a canopy, not the ground
# Slopes (ours): ground steeper than this many degrees across slope_baseline metres is an
# obstacle; the worlds' knolls reach 27-50 degrees, their gentle hills stay below 14.
max_slope: 20.0          # 0: off
slope_baseline: 1.0      # m
# Grass against rigid parts (ours; hip_costmap_node's keys): band cells within the model's
# range (8 m) that the classifier calls grass by the map's shape leave the obstacle layer,
# neither lethal nor inflated (grass_classifier.hpp; labels the robot gathered itself on
# training layouts, models/grass_cells.md). The threshold keeps 95 % of the rigid
# training cells lethal (models/grass_cells.json, threshold_at_rigid_kept), the best of
# three on development layouts (docs/PLANNER.md). "" for grass_model: no classifier
# (hip_costmap_no_grass.yaml; campaign v6 and earlier ran so).
grass_model: grass_cells.txt   # in models/ ($HIP_MODELS_DIR)
grass_threshold: 0.08314108574016715  # P(rigid) below which a cell is passable
# Beyond grass_near_range m a cell is freed only below grass_far_threshold; 0: off (tried
# on development pairs, no gain: hip_costmap_grass_far.yaml, docs/PLANNER.md).
grass_near_range: 0.0
grass_far_threshold: 0.0
# costmap_2d inflation: 254 lethal, 253 within the inscribed radius, then
# 252 * exp(-w (d - r_inscribed)) out to the inflation radius
inscribed_radius: 0.0    # m: none, the planner's footprint holds the body (its half width
                         # is 0.335 m); 0.33 counted it twice (hip_costmap_inscribed.yaml)
inflation_radius: 0.55   # m (costmap_2d default)
cost_scaling_factor: 10.0
# The normalisation: the paper's stated intent, a lethal cell costs alpha = eta / H
# (C = alpha * exp((C' - 254)/T)), not its formula's grid-wide softmax
# C = alpha * exp(C'/T) / sum exp(C'/T), under which each of n lethal cells costs ~alpha / n
# (grid_softmax: 1, variant paper).
alpha: 6.4               # eta / H
temperature: 1.0
grid_softmax: 0          # 0: a lethal cell costs alpha; 1: the paper's formula (cost_grid.hpp)
unknown_value: 0         # C' of unknown cells: 0 = free

# The node's own
odom_frame: odom
base_frame: base_link
tf_timeout: 0.5          # s to wait for the tf of a cloud that came first (it is skipped after)
reset_jump_speed: 5.0    # m/s: a faster jump of the robot in odom is a reset, and the map is cleared
reset_topic: /husky_sim/episode_start  # std_msgs/Header: each message clears the map ("" for none)
publish_rate: 2.0        # Hz, grid updates and publications
marker_rate: 0.5         # Hz, occupied voxel markers
