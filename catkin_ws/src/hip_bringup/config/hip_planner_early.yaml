# Variant of hip_planner.yaml: recovery's no-progress trigger sooner (1.5 m in 4 s, not
# 2 m in 6 s), so that an attempt has time to make the 3 m in 10 s the trapped heuristic
# asks for. For development comparisons (development_body.yaml).
recovery_progress_window: 4.0
recovery_progress_distance: 1.5
