# HIP with the grass classifier (the 8 m model at its 95 % threshold, and out to 15 m) on
# the autumn development pairs of development_costmap_unfamiliar.yaml (seeds 0-299, the
# shipped HIP's records): the classifier reads the map's shape alone, so a change of
# colours should not move it, but autumn has two rigid kinds of its own.
# python -m hip_eval campaign <this file> --out docs/results/development_grass_autumn.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions: ["hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95"]
  - worlds: [in_distribution_autumn]
    conditions: ["hip,phi=0.25,costmap_variant=grass_range_15"]
