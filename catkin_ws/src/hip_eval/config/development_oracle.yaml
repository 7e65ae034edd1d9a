# The strong oracle (its global map also blocks ground steeper than oracle_max_slope
# degrees) against the paper's, on development layouts 50-59 only.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_oracle.yaml \
#     --out docs/results/development_oracle.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["oracle", "oracle,oracle_max_slope=20", "oracle,oracle_max_slope=25",
                 "oracle,oracle_max_slope=30", "oracle,oracle_max_slope=34.4"]
