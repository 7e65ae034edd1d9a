# Variant of hip_planner.yaml: when boxed in (no trajectory clear of lethal cells) at two
# replans in a row, back out 0.8 m along the driven path and mark the disc towards the
# least lethal trajectory, instead of driving it; once a goal. With the grass classifier
# most lethal cells near the robot are rigid, and being boxed in by rigid parts began
# most first mapped collisions on development pairs (bench/results/contact_study.json).
# For development comparisons (development_grass_boxed.yaml). Twice a goal, and with no
# driven path needed (at 78ec5bf), 48 of its first 79 episodes ended trapped:
# docs/results/development_grass_boxed_78ec5bf.jsonl.
recovery_boxed_replans: 2
recovery_boxed_min_lethal: 1
recovery_boxed_max_attempts: 1
