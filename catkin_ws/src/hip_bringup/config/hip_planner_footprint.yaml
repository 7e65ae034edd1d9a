# Variant of hip_planner.yaml (ours, not the paper's): a trajectory position costs the
# dearest cell under the Husky's footprint along its heading (0.99 m chassis length,
# 0.67 m across, the A200's outline; the simulated body is 0.90 m across its wheel spheres,
# husky_sim/physics.hpp), not the cell under its centre.
footprint_length: 0.99
footprint_width: 0.67
