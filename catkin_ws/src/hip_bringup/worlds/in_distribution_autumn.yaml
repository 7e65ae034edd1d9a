# The in-distribution world in another season: the same terrain, the same classes
# and, layout for layout, the same placement as in_distribution.yaml (a layout seed
# gives the same parts here), but the ground, the grass, the bushes and the trees
# wear autumn colours, and the rocks a cold grey. Only appearance differs, so LiDAR
# and the costmap see exactly what they see there; the camera sees colours no
# training world has (nothing is ever collected here). It asks whether the learner
# survives a change of appearance and whether HIP notices when it does not. Used on
# development layouts 50-59 (and evaluation layouts >= 100 for the campaign only).
name: in_distribution_autumn

terrain:
  size: [60.0, 60.0]      # m, centred on the origin
  resolution: 0.5         # m per heightfield cell
  color: [0.55, 0.47, 0.36]  # dry, pale ground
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
        color: [0.22, 0.18, 0.16]  # dark, wet bark
        texture: noise
        texture_scale: 0.1
      - shape: sphere     # canopy: seen by the sensors, far above the robot
        radius: [1.2, 2.0]
        height: [1.8, 3.0]
        z: [2.2, 3.2]
        color: [0.78, 0.45, 0.08]  # orange leaves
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
        color: [0.52, 0.16, 0.08]  # red-brown leaves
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
        color: [0.36, 0.38, 0.44]  # cold blue-grey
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
        color: [0.62, 0.42, 0.26]  # brown, dry grass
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
