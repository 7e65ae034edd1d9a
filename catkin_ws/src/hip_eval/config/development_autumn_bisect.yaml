# Bisecting campaign v3's autumn loss on the 300 pairs of development_autumn_300.yaml
# (autumn world, layouts 50-59, 30 a layout). Group 1, Costmap-only, runs with campaign
# v2's code (a worktree of 13296ec, `--groups 1`) and today's: it uses neither the
# admissibility rule nor the learner, so a loss there lies in the footprint, the
# cost-to-go's inflation or the harness. Group 2 runs today's HIP with v2's footprint and
# inflation (`padded`) and without the admissibility rule (`admissible_off`). Group 3:
# Costmap-only with v2's footprint and inflation. Group 4: Costmap-only with one half of
# `padded` each, v2's inflation (`inflation_v2`) or v2's width (`width_v2`).
# python -m hip_eval campaign <this file> --out docs/results/development_autumn_bisect.jsonl
# (v2's code: --groups 1 --out docs/results/development_autumn_bisect_13296ec.jsonl)
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions: [costmap]
  - worlds: [in_distribution_autumn]
    conditions: ["hip,planner_variant=padded", "hip,planner_variant=admissible_off"]
  - worlds: [in_distribution_autumn]
    conditions: ["costmap,planner_variant=padded"]
  - worlds: [in_distribution_autumn]
    conditions: ["costmap,planner_variant=inflation_v2", "costmap,planner_variant=width_v2"]
