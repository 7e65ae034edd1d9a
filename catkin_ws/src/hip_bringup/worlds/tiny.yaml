# A small world with one of each thing at known places, for tests.
name: tiny

terrain:
  size: [24.0, 24.0]
  resolution: 0.25
  texture: noise
  hills:
    - at: [7.0, -7.0]     # a steep knoll in the south-east corner
      height: 3.0
      radius: 1.6

geofence:
  x: [-10.0, 10.0]
  y: [-10.0, 10.0]

classes:
  - name: tree
    label: rigid obstacle
    rigid: true
    random_yaw: false
    placement: {type: fixed, positions: [[5.0, 3.0]]}
    parts:
      - {shape: cylinder, radius: 0.25, height: 4.0, color: [0.33, 0.22, 0.13]}
      - {shape: sphere, radius: 1.5, height: 2.4, z: 2.8, color: [0.12, 0.42, 0.12], collides: false}

  - name: bush
    label: rigid obstacle
    rigid: true
    random_yaw: false
    placement: {type: fixed, positions: [[4.0, 0.0]]}
    parts:
      - {shape: sphere, radius: 0.5, height: 0.7, color: [0.13, 0.3, 0.1], texture: noise}

  - name: wall
    label: novel rigid obstacle
    rigid: true
    random_yaw: false
    placement: {type: fixed, positions: [[0.0, 6.0]]}
    parts:
      - {shape: box, length: 4.0, width: 0.2, height: 1.5, color: [0.85, 0.12, 0.7], texture: stripes}

  - name: tall_grass
    label: traversable vegetation
    rigid: false
    speed_factor: 0.7
    random_yaw: false
    placement:
      type: fixed
      positions: [[-4.0, -0.6], [-4.0, -0.2], [-4.0, 0.2], [-4.0, 0.6],
                  [-3.6, -0.6], [-3.6, -0.2], [-3.6, 0.2], [-3.6, 0.6],
                  [-3.2, -0.6], [-3.2, -0.2], [-3.2, 0.2], [-3.2, 0.6],
                  [-2.8, -0.6], [-2.8, -0.2], [-2.8, 0.2], [-2.8, 0.6]]
    parts:
      - {shape: cone, radius: 0.15, height: 0.8, color: [0.72, 0.68, 0.3], texture: stripes}
