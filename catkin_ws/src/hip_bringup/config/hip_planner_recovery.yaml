# Variant of hip_planner.yaml: recovery behaviours on (hip_planner/recovery.hpp), as
# development_recovery.yaml measured them; since then the shipped value (kept so that those
# records replay).
recovery: true
