# Adaptive phi up to 1 (Costmap-only's weights) on the most unfamiliar scenes, in place
# of the shipped 0.95, on the 300 autumn development pairs of
# development_autumn_bisect.yaml (layouts 50-59, 30 a layout); from 0.75 (shipped) and
# from 0.25 (campaign v3's best fixed phi). Compared with that file's
# "hip,planner_variant=padded" (the shipped configuration) and costmap.
# python -m hip_eval campaign <this file> --out docs/results/development_unfamiliar.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions: ["hip,planner_variant=padded,phi_unfamiliar=1", "hip,planner_variant=padded,phi=0.25,phi_unfamiliar=1"]
