# HIP with the grass classifier at the 95 % threshold and its verdicts kept out of range
# (costmap variant grass_classifier+grass_threshold_95+grass_memory), on the 300 pairs a
# world of development_grass_threshold_95.yaml (and of
# development_costmap_unfamiliar_dense.jsonl, the shipped HIP).
# python -m hip_eval campaign <this file> --out docs/results/development_grass_memory.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      ["hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95+grass_memory"]
