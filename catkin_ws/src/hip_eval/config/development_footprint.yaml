# Issue 14 on development layouts 50-59 only (never the evaluation layouts), the shipped
# models. development_low_band.jsonl showed HIP deciding as the Learner even with a
# costmap that marks rocks and bushes: its robots stuck at rocks the costmap had marked,
# brushed by the Husky's corners while the trajectory's centre points stayed clear. Here
# the trajectory positions cost the dearest cell under the footprint
# (planner_variant=footprint), with the low band and lethal cells priced at alpha, at
# phi 0.5 and 0.25, and with steep slopes marked as obstacles (costmap variant slopes).
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_footprint.yaml \
#     --out docs/results/development_footprint.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.5,costmap_variant=grass_lethal+alpha_per_cell,planner_variant=footprint",
                 "hip,phi=0.25,costmap_variant=grass_lethal+alpha_per_cell,planner_variant=footprint",
                 "costmap,costmap_variant=grass_lethal+alpha_per_cell,planner_variant=footprint",
                 "hip,costmap_variant=alpha_per_cell+slopes,planner_variant=footprint",
                 "hip,phi=0.5,costmap_variant=grass_lethal+alpha_per_cell+slopes,planner_variant=footprint"]
