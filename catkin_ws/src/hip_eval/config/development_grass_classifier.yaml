# HIP and Costmap-only with the costmap's grass classifier (costmap variant
# grass_classifier, models/grass_cells.txt): what it buys on the dense worlds'
# development goals, against what a perfect one would (development_privileged_grid.yaml).
# The 300 pairs a world of development_v4.yaml, whose file holds Costmap-only on them
# (and development_costmap_unfamiliar_dense.jsonl the shipped HIP).
# python -m hip_eval campaign <this file> --out docs/results/development_grass_classifier.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.25,costmap_variant=grass_classifier"]
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["costmap,costmap_variant=grass_classifier"]
