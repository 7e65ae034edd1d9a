# The shipped configuration (hip_costmap.yaml and hip_planner.yaml as committed
# with this file: the band from 0.15 m, lethal cells at alpha, slopes, the footprint, the
# cost-to-go's aim, -log q capped at eta, phi 0.75), on development layouts 50-59 only,
# the shipped models: HIP, the Learner and Costmap-only on the same start/goal pairs.
# The configuration was chosen on development_rocks.jsonl and development_cap.jsonl.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_shipped.yaml \
#     --out docs/results/development_shipped.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip", "learner", "costmap"]
