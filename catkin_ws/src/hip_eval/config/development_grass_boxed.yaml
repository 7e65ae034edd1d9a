# HIP as shipped (the grass classifier at the 95 % threshold) backing out when boxed in
# (planner variant boxed: two replans in a row with no trajectory clear of lethal cells,
# then 0.8 m back along the driven path, once a goal). Boxed in by rigid parts
# began 18 / 19 of 28 / 39 first mapped collisions on development pairs
# (bench/results/contact_study.json). The 300 pairs a world of
# development_grass_threshold_95.yaml.
# python -m hip_eval campaign <this file> --out docs/results/development_grass_boxed.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95,planner_variant=boxed"
