# Variant of hip_planner.yaml: without the admissibility rule (direction may buy a
# collision, as before it). For development comparisons.
admissible_quantile: 0.0
