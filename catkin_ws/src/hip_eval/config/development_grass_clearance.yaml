# HIP with the grass classifier at the 95 % threshold, and more clearance from what stays
# lethal: the simulated body's padded footprint (planner variant body05: 1.19 x 1.00 m,
# the cost-to-go grown by 0.5 m) or a clearance cost (costmap variant clearance). With
# grass freed the robot is boxed in less often, so the room these cost may be there now.
# The 300 pairs a world of development_grass_threshold_95.yaml.
# python -m hip_eval campaign <this file> --out docs/results/development_grass_clearance.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95,planner_variant=body05"
      - "hip,phi=0.25,costmap_variant=grass_classifier+grass_threshold_95+clearance"
