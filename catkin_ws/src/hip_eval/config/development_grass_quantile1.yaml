# HIP as shipped (the grass classifier at the 95 % threshold) with the admissibility rule
# at its strictest (planner variant quantile1: q = 1, not 0.5). With the classifier most
# lethal cells near the robot are rigid, and out of distribution 10 of 39 first mapped
# collisions on development pairs were a lethal trajectory the learner's liking admitted
# while a clear one existed (bench/results/contact_study.json). The 300 pairs a world of
# development_grass_threshold_95.yaml.
# python -m hip_eval campaign <this file> --out docs/results/development_grass_quantile1.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95,planner_variant=quantile1"
