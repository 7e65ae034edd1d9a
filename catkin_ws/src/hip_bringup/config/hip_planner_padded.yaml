# Variant of hip_planner.yaml as development_padded.yaml measured it: the footprint padded
# by 0.1 m on every side. Since then the shipped values (kept so that those records replay).
footprint_length: 1.19
footprint_width: 0.87
cost_to_go_inflation: 0.435
