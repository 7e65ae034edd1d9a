# On development layouts 50-59 only (never the evaluation layouts), the shipped
# models. The Learner's failures in the dense worlds end at rocks, rock piles, bushes and
# thickets (0.35-0.85 m tall), which the default height band (1.0-1.2 m) never marks: a
# geometric term that could help must see them, and a band that sees them sees the tall
# grass too (the paper's dilemma). Here the costmap marks everything from 0.25 m
# (grass_lethal) and prices a lethal cell at alpha (alpha_per_cell); HIP at phi 0.75 and
# 0.5, and with phi rising from 0.5 to 0.95 as the learner's unfamiliarity grows
# (adaptive_phi). Learner, Costmap and HIP with the defaults are development_hard.jsonl's.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_low_band.yaml \
#     --out docs/results/development_low_band.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["costmap,costmap_variant=grass_lethal+alpha_per_cell",
                 "hip,costmap_variant=grass_lethal+alpha_per_cell",
                 "hip,phi=0.5,costmap_variant=grass_lethal+alpha_per_cell",
                 "hip,phi=0.5,adaptive_phi=1,costmap_variant=grass_lethal+alpha_per_cell"]
