# Variant of hip_planner.yaml: the cost-to-go grows the lethal cells by 0.8 m, not the
# footprint's half width, so that it prefers gaps with room to spare at the sides. For
# development comparisons (development_clearance.yaml).
cost_to_go_inflation: 0.8
