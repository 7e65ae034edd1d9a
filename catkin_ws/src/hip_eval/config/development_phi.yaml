# Phi on the shipped configuration (development_shipped.yaml: HIP at phi 0.75,
# the Learner = phi 0, Costmap-only = phi 1), on development layouts 50-59 only: the
# fixed phi 0.5 and 0.9, and adaptive phi (0.75 rising to 0.95 with the learner's
# unfamiliarity), on the same start/goal pairs.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_phi.yaml \
#     --out docs/results/development_phi.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,adaptive_phi=1", "hip,phi=0.9", "hip,phi=0.5"]
