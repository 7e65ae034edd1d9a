# Variant of hip_planner.yaml: adaptive phi as campaign v5 shipped it, rising to 0.95 (not
# 1) at unfamiliarity_high, where the learner keeps a say in the admissibility rule. Kept
# so that campaign v5's HIP replays (`hip_eval replay` cannot set a variant on its records:
# run the condition "hip,planner_variant=ramp_v5").
phi_unfamiliar: 0.95
