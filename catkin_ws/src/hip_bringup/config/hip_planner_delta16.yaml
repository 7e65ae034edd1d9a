# Variant of hip_planner.yaml (ours; development): the directive region's step lowered
# from eta (64) to 16, below what phi x alpha x H can charge a trajectory through
# lethal cells, so geometry can send the robot around an obstacle out of the 2 m corridor.
directive_delta: 16.0
