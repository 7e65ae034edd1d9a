# Variant of hip_planner.yaml: the footprint padded by 0.1 m on every side (move_base's
# footprint_padding), for a robot that tracks its plan imperfectly; the cost-to-go's
# growth to match. For development comparisons.
footprint_length: 1.19
footprint_width: 0.87
cost_to_go_inflation: 0.435
