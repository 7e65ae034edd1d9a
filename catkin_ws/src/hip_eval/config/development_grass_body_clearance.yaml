# HIP with the grass classifier at the 95 % threshold (shipped), with both of the two
# clearance changes of development_grass_clearance.yaml at once: the simulated body's
# padded footprint (planner variant body05: 1.19 x 1.00 m, the cost-to-go grown by 0.5 m)
# and the clearance cost (costmap variant clearance). Each alone cut the episodes with a
# mapped collision in distribution (73 and 84 against 96 of 300) without costing goals
# beyond chance. The 300 pairs a world of development_grass_threshold_95.yaml.
# python -m hip_eval campaign <this file> --out docs/results/development_grass_body_clearance.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95+clearance,planner_variant=body05"
