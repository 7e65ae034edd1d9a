# HIP and Costmap-only with a cost grid that tells grass from rigid parts perfectly
# (hip_eval.privileged: lethal cells and costs away from every rigid part cleared): how
# many of the dense worlds' development goals a cell-level grass classifier would buy.
# A diagnostic, never a method. The 300 pairs a world of development_v4.yaml, whose file
# holds Costmap-only on them (and development_costmap_unfamiliar_dense.jsonl the shipped HIP).
# The grid keeps ground steeper than the costmap's max_slope and what lies outside the
# geofence. Its first run (59ca310, docs/results/development_privileged_grid_v1.jsonl, with
# Costmap-only beside HIP) cleared the slope layer's cells too, and capsized three times
# as often.
# python -m hip_eval campaign <this file> --out docs/results/development_privileged_grid.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.25,privileged_grid=1"]
