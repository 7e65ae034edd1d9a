# HIP as shipped (the grass classifier at the 95 % threshold) with the admissibility rule
# at q = 1 (planner variant quantile1) and the clearance cost (costmap variant clearance),
# which reached the most goals in distribution of the changes tried on the classifier
# (253 against 245 of 300, not beyond chance). The 300 pairs a world of
# development_grass_threshold_95.yaml.
# python -m hip_eval campaign <this file> --out docs/results/development_grass_quantile1_clearance.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95+clearance,planner_variant=quantile1"
