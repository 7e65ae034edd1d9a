# Trapped ends most failures of the shipped HIP on layouts 50-59, many inside a thicket
# the cost-to-go led into (a metre through a blocked cell counts as 5): keeping out of
# them, on development layouts only. `blocked8`: a blocked metre counts as 9; `wide`: the
# cost-to-go grows lethal cells by 0.8 m (not 0.5). Neither helped HIP (68 / 64 and 70 / 64
# goals in / out against the shipped 74 / 67 of development_body.jsonl): not shipped.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_clearance.yaml \
#     --out docs/results/development_clearance.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,planner_variant=blocked8"
      - "hip,planner_variant=wide"
      - "costmap,planner_variant=blocked8"
      - "costmap,planner_variant=wide"
