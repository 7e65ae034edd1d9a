# development_costmap_unfamiliar.yaml on 300 more autumn development pairs (seeds 300-599,
# layouts 50-59, 30 a layout), with the shipped ramp and Costmap-only beside it, named as
# there so that the files concatenate into 600 pairs.
# python -m hip_eval campaign <this file> --out docs/results/development_costmap_unfamiliar_more.jsonl
episodes: 300
first_seed: 300
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions: ["hip,planner_variant=padded,phi=0.25",
                 "hip,planner_variant=padded+costmap_unfamiliar,phi=0.25",
                 "costmap,planner_variant=padded"]
