# Variant of hip_planner.yaml: no recovery behaviours and the cost-to-go on the
# costmap's rolling window alone, as shipped before development_recovery.yaml (its "hip"
# and "costmap" records, and every earlier record, ran so).
recovery: false
cost_to_go_global: 0
