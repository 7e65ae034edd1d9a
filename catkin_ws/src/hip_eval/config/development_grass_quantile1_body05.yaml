# HIP as shipped (the grass classifier at the 95 % threshold) with the two planner changes
# that each cut mapped collisions in distribution on these pairs without costing goals
# beyond chance: the admissibility rule at q = 1 (planner variant quantile1: 79 against 96
# episodes of 300) and the simulated body's padded footprint (body05: 73 against 96). They
# answer different first causes (a lethal trajectory the learner admitted; the body check
# missing a part). The 300 pairs a world of development_grass_threshold_95.yaml.
# python -m hip_eval campaign <this file> --out docs/results/development_grass_quantile1_body05.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95,planner_variant=quantile1+body05"
