# The body counted once with a padded footprint (planner variant `padded`), with and
# without the admissibility rule, on development layouts 50-59 only, the same pairs as
# development_admissible.yaml (whose records hold the other conditions).
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_padded.yaml \
#     --out docs/results/development_admissible.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,planner_variant=padded"
      - "costmap,planner_variant=padded"
