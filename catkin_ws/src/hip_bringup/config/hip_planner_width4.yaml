# Variant of hip_planner.yaml (ours; development): the directive region 4 m wide instead
# of the paper's 2 m, so a trajectory that swerves around an obstacle can still end in it.
directive_width: 4.0
