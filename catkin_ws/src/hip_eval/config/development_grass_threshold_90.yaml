# HIP with the grass classifier at a looser threshold (costmap variant
# grass_classifier+grass_threshold_90: passable below the P(rigid) that keeps 90 % of the
# rigid training cells lethal, not 99 %): more grass freed, more rigid cells with it. The
# 300 pairs a world of development_grass_classifier.yaml (and of
# development_costmap_unfamiliar_dense.jsonl, the shipped HIP).
# python -m hip_eval campaign <this file> --out docs/results/development_grass_threshold_90.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_90"]
