# HIP with the grass classifier out to 15 m (costmap variant grass_range_15, at its 95 %
# threshold), on the 300 pairs a world of development_grass_threshold_95.yaml (the 8 m
# model at its 95 % threshold) and development_costmap_unfamiliar_dense.jsonl (no classifier).
# python -m hip_eval campaign <this file> --out docs/results/development_grass_range.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.25,costmap_variant=grass_range_15"]
