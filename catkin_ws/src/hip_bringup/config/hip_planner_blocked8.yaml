# Variant of hip_planner.yaml: a metre through a cell the robot cannot enter counts as 9 in
# the cost-to-go, not 5, so that it routes round a thicket rather than into it (trapped
# HIP episodes on layouts 50-59 end inside one). For development comparisons
# (development_clearance.yaml).
cost_to_go_blocked_cost: 8.0
