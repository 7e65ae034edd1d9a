# The strict admissibility rule (planner variant quantile1), alone and with the body's
# padded footprint (quantile1+body05), on the autumn development pairs of
# development_grass_autumn.yaml (the shipped HIP's records there): what they would cost
# where the learner is least familiar (adaptive phi near 1 gives it no say in the rule).
# python -m hip_eval campaign <this file> --out docs/results/development_grass_quantile1_autumn.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions:
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95,planner_variant=quantile1"
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95,planner_variant=quantile1+body05"
