# The sparse out-of-distribution world: in_distribution_sparse plus obstacle classes
# never seen in training (painted walls, blue crates); the first campaign's benchmark,
# kept unchanged. Never collect data here. The dense one is out_of_distribution.yaml.
name: out_of_distribution_sparse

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
    placement: {type: uniform, density: 0.008, min_spacing: 3.0}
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
    placement: {type: uniform, density: 0.012, min_spacing: 1.0}
    parts:
      - shape: sphere
        radius: [0.35, 0.6]
        height: [0.5, 0.85]
        color: [0.13, 0.3, 0.1]
        texture: noise
        texture_scale: 0.08
        texture_contrast: 0.5

  - name: rock
    label: rigid obstacle
    rigid: true
    placement: {type: uniform, density: 0.008, min_spacing: 1.0}
    parts:
      - shape: sphere
        radius: [0.3, 0.6]
        height: [0.35, 0.6]
        z: -0.05
        color: [0.47, 0.46, 0.44]
        texture: noise
        texture_scale: 0.15
        texture_contrast: 0.25

  - name: tall_grass
    label: traversable vegetation
    rigid: false
    speed_factor: 0.7     # the robot pushes through at up to 70% of its speed
    random_yaw: false
    placement: {type: patches, patches: 14, patch_radius: [2.5, 5.0], density: 4.0}
    parts:
      - shape: cone       # one tuft
        radius: [0.08, 0.15]
        height: [0.55, 0.95]
        color: [0.72, 0.68, 0.3]
        texture: stripes
        texture_scale: 0.12
        texture_contrast: 0.2

  # --- novel classes, absent from in_distribution.yaml ---
  - name: painted_wall
    label: novel rigid obstacle
    rigid: true
    placement: {type: uniform, density: 0.004, min_spacing: 4.0}
    parts:
      - shape: box
        length: [3.0, 6.0]
        width: 0.2
        height: [1.2, 2.0]
        z: -0.1
        color: [0.85, 0.12, 0.7]
        texture: stripes
        texture_scale: 0.25
        texture_contrast: 0.4

  - name: blue_crate
    label: novel rigid obstacle
    rigid: true
    placement: {type: uniform, density: 0.003, min_spacing: 2.0}
    parts:
      - shape: box
        length: [0.7, 1.0]
        width: [0.7, 1.0]
        height: [0.6, 0.9]
        color: [0.1, 0.25, 0.85]
        texture: checker
        texture_scale: 0.2
        texture_contrast: 0.3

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
