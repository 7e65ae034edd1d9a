# Variant of hip_planner.yaml: the cost-to-go on the costmap's lethal cells as they come
# (right for a costmap with an inscribed radius: costmap variant `inscribed`; with both,
# and admissible_off, HIP as shipped before). For development comparisons.
cost_to_go_inflation: 0.0
