# The body counted once and the admissibility rule (docs/PLANNER.md), on development
# layouts 50-59 only, against HIP as shipped before them (costmap variant `inscribed`,
# planner variants admissible_off + ctg_uninflated), the body counted once without the
# rule (admissible_off), and Costmap-only before and after.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_admissible.yaml \
#     --out docs/results/development_admissible.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,costmap_variant=inscribed,planner_variant=admissible_off+ctg_uninflated"
      - "hip,planner_variant=admissible_off"
      - "hip"
      - "costmap,costmap_variant=inscribed,planner_variant=ctg_uninflated"
      - "costmap"
