# Variant of hip_planner.yaml: the cost-to-go over everything mapped since the goal
# (hip_planner/global_lethal_layer.hpp), as development_recovery.yaml measures it.
cost_to_go_global: 1
