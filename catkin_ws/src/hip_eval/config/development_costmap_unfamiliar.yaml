# On the scenes the learner knows least, should HIP plan as Costmap-only does? Campaign v5's
# autumn world (the learner's unfamiliarity about 2 there, where the ramp reaches its top)
# lost goals to Costmap-only (173 against 203); the 300 autumn development pairs of
# development_v4.yaml had the shipped ramp short of Costmap-only too (199 against 208).
# `costmap_unfamiliar`: the ramp reaches phi 1 (not 0.95), and at phi 1 the learner has
# no say in the admissibility rule either (hybrid_planner.cpp), so HIP is Costmap-only
# there. Autumn only, on the 300 pairs of development_v4.yaml (seeds 0-299, layouts 50-59,
# 30 a layout): development_v4.jsonl holds the shipped ramp and development_autumn_bisect.jsonl
# Costmap-only ("costmap,planner_variant=padded") on them; this file's condition is named so
# that they concatenate. development_costmap_unfamiliar_more.yaml: 300 more pairs.
# python -m hip_eval campaign <this file> --out docs/results/development_costmap_unfamiliar.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions: ["hip,planner_variant=padded+costmap_unfamiliar,phi=0.25"]
