# Variant of hip_planner.yaml (ours; development): the directive region's step at 8.
directive_delta: 8.0
