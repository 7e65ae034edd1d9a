# Variant of hip_planner.yaml: the simulated Husky's collision body (0.99 x 0.90 m, as
# hip_planner_body.yaml) padded by 0.1 m along and 0.05 m across; the cost-to-go grown by
# its half width. For development comparisons (development_body.yaml).
footprint_length: 1.19
footprint_width: 1.00
cost_to_go_inflation: 0.5
