# The in-distribution world, dense: the benchmark's world and the classes the
# learner is trained among. Layouts come from a layout seed (data collection,
# development and evaluation keep their seeds apart), so this one file describes
# every training and test layout. Calibrated on baselines only (Random, Straight,
# Oracle on development layouts 50-59, docs/SIMULATOR.md) and then frozen.
#
# As the paper's simulator: an enclosed geofence where dense rigid trees, bushes
# and rocks and traversable tall grass are scattered throughout, with dead ends
# among small rigid obstacles (rock piles and thickets that close a passage) and
# grass patches a straight line must cross. The dilemma is built in: tall grass
# (0.55-0.95 m, passable) is as tall as bushes (0.5-0.85 m) and taller than rocks
# (0.35-0.6 m), which are rigid; any LiDAR height band that passes grass passes
# bushes and rocks too. The camera tells them apart by colour and texture.
# in_distribution_sparse.yaml is the first, sparse benchmark.
name: in_distribution

terrain:
  size: [60.0, 60.0]      # m, centred on the origin
  resolution: 0.5         # m per heightfield cell
  color: [0.42, 0.34, 0.22]
  texture: noise
  texture_scale: 0.4
  hills:
    - count: 10           # gentle rolling ground
      height: [0.3, 1.5]
      radius: [4.0, 9.0]
    - count: 3            # steep knolls: slopes beyond the capsize angle
      height: [2.5, 4.0]
      radius: [2.0, 3.0]

geofence:                 # starts and goals lie inside; the terrain extends beyond
  x: [-22.0, 22.0]
  y: [-22.0, 22.0]

classes:
  - name: tree
    label: rigid obstacle
    rigid: true
    placement: {type: uniform, density: 0.025, min_spacing: 2.0}
    parts:
      - shape: cylinder   # trunk
        radius: [0.15, 0.3]
        height: [3.0, 5.0]
        color: [0.33, 0.22, 0.13]
        texture: noise
        texture_scale: 0.1
      - shape: sphere     # canopy: seen by the sensors, far above the robot
        radius: [1.2, 2.0]
        height: [1.8, 3.0]
        z: [2.2, 3.2]
        color: [0.12, 0.42, 0.12]
        texture: noise
        texture_scale: 0.25
        collides: false

  - name: bush
    label: rigid obstacle
    rigid: true
    placement: {type: uniform, density: 0.04, min_spacing: 1.0}
    parts: &bush_parts
      - shape: sphere
        radius: [0.35, 0.6]
        height: [0.5, 0.85]
        color: [0.13, 0.3, 0.1]
        texture: noise
        texture_scale: 0.08
        texture_contrast: 0.5

  - name: thicket         # bushes in clumps: passages that close, dead ends
    label: rigid obstacle
    rigid: true
    placement: {type: patches, patches: 10, patch_radius: [2.0, 3.5], density: 0.45, min_spacing: 0.9}
    parts: *bush_parts

  - name: rock
    label: rigid obstacle
    rigid: true
    placement: {type: uniform, density: 0.03, min_spacing: 1.0}
    parts: &rock_parts
      - shape: sphere
        radius: [0.3, 0.6]
        height: [0.35, 0.6]
        z: -0.05
        color: [0.47, 0.46, 0.44]
        texture: noise
        texture_scale: 0.15
        texture_contrast: 0.25

  - name: rock_pile       # rocks in clumps: passages that close, dead ends
    label: rigid obstacle
    rigid: true
    placement: {type: patches, patches: 10, patch_radius: [1.5, 3.0], density: 0.6, min_spacing: 0.8}
    parts: *rock_parts

  - name: tall_grass
    label: traversable vegetation
    rigid: false
    speed_factor: 0.7     # the robot pushes through at up to 70% of its speed
    random_yaw: false
    placement: {type: patches, patches: 30, patch_radius: [2.5, 5.5], density: 4.0}
    parts:
      - shape: cone       # one tuft
        radius: [0.08, 0.15]
        height: [0.55, 0.95]
        color: [0.72, 0.68, 0.3]
        texture: stripes
        texture_scale: 0.12
        texture_contrast: 0.2

sim:
  frame_rate_hz: 30.0
  physics_rate_hz: 120.0
  camera:
    width: 100
    height: 100
    hfov_deg: 100.0
    rate_hz: 5.0
    max_range: 30.0
    mount: [0.3, 0.0, 0.55]
    pitch_deg: 10.0
  lidar:
    beams: 16
    vfov_deg: [-15.0, 15.0]
    horizontal_samples: 360
    rate_hz: 10.0
    max_range: 25.0
    mount: [0.0, 0.0, 0.75]
