# On development layouts 50-59 only (never the evaluation layouts), the shipped
# models. HIP with a costmap that marks rocks and bushes still decided as the Learner
# (development_low_band.jsonl): where every trajectory ending in the paper's directive
# region runs into marked cells, the region's delta keeps the robot pushing into them.
# Here the band starts at 0.15 m (costmap variant rocks: a rock's rim stops the
# chassis), lethal cells cost alpha, steep slopes are obstacles, the footprint is
# checked (planner variant footprint), and the region aims along the cost-to-go
# (planner variant lookahead); HIP at phi 0.5 and 0.25, without the cost-to-go at
# phi 0.5, and Costmap-only with the same geometry.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_rocks.yaml \
#     --out docs/results/development_rocks.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.5,costmap_variant=rocks+alpha_per_cell+slopes,planner_variant=footprint+lookahead",
                 "hip,phi=0.25,costmap_variant=rocks+alpha_per_cell+slopes,planner_variant=footprint+lookahead",
                 "costmap,costmap_variant=rocks+alpha_per_cell+slopes,planner_variant=footprint+lookahead",
                 "hip,phi=0.5,costmap_variant=rocks+alpha_per_cell+slopes,planner_variant=footprint"]
