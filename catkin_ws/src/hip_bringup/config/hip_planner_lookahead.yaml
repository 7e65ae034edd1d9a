# Variant of hip_planner.yaml (ours, not the paper's): the directive region aims 4.5 m
# along the costmap's cost-to-go (its far end: directive_offset + directive_length / 2),
# and a metre through a cell the costmap marks counts as 5 (so that with a low height
# band, which marks tall grass too, grass is a detour and not a dead end).
cost_to_go_lookahead: 4.5
cost_to_go_blocked_cost: 4.0
