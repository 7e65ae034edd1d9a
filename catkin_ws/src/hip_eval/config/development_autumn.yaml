# Campaign v3's shipped HIP lost to Costmap-only in the autumn world (167 against 188 of
# 300; campaign v2's HIP reached 202 there): which of v3's changes does it? On the
# development layouts 50-59 of the autumn world only: the shipped HIP, the same with
# campaign v2's 1.19 x 0.87 m footprint (`padded`), the same without the admissibility
# rule (`admissible_off`), and Costmap-only.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_autumn.yaml \
#     --out docs/results/development_autumn.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution_autumn]
    conditions:
      - "hip"
      - "hip,planner_variant=padded"
      - "hip,planner_variant=admissible_off"
      - "costmap"
