# Variant of hip_planner.yaml: the footprint of the simulated Husky's collision body, not
# of the A200's outline: its 0.987 m chassis and 0.90 m across its wheels (spheres of
# 0.165 m on a 0.571 m track, husky_sim/physics.hpp), padded by 0.1 m on every side; the
# cost-to-go grown by its half width. For development comparisons (development_body.yaml).
footprint_length: 1.19
footprint_width: 1.10
cost_to_go_inflation: 0.55
