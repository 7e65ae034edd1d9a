# Choosing campaign v4's configuration on the development layouts 50-59 (300 pairs a
# world, 30 a layout; the autumn pairs are development_autumn_bisect.yaml's). v2's
# footprint and inflation (`padded`) won back campaign v3's autumn loss there, for HIP
# and Costmap-only alike; with it: adaptive phi from 0.25 in place of 0.75 (the campaign
# v3 sweep's best fixed phi, never tried on development), and, in autumn, the
# admissibility rule off (which alone won the loss back too).
# python -m hip_eval campaign <this file> --out docs/results/development_v4.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions: ["hip,planner_variant=padded,phi=0.25", "hip,planner_variant=padded+admissible_off"]
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,planner_variant=padded", "hip,planner_variant=padded,phi=0.25"]
