# Variant of hip_planner.yaml: recovery behaviours on (hip_planner/recovery.hpp), as
# development_recovery.yaml measures them.
recovery: 1
