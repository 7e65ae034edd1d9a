# Variant of hip_planner.yaml: adaptive phi reaches 1 (in place of 0.95) at
# unfamiliarity_high, where the learner then has no say in the sum nor in the
# admissibility rule: on the scenes it knows least HIP plans as Costmap-only does.
# For development comparisons (development_costmap_unfamiliar.yaml); the shipped value since
# campaign v6.
phi_unfamiliar: 1.0
