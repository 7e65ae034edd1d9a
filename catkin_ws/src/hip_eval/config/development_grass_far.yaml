# HIP as shipped (the grass classifier at the 95 % threshold, the admissibility rule at
# q = 1) with a stricter threshold beyond 3.5 m (costmap variant grass_far: the model's
# own, 99 % of the rigid training cells kept). The 300 pairs a world of
# development_grass_quantile1.yaml, whose condition is HIP as shipped.
# python -m hip_eval campaign <this file> --out docs/results/development_grass_far.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95+grass_far,planner_variant=quantile1"
