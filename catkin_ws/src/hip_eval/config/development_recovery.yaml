# Recovery behaviours and the global cost-to-go (docs/PLANNER.md), on development
# layouts 50-59 only: HIP and Costmap-only as shipped, then with each change.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_recovery.yaml \
#     --out docs/results/development_recovery.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip"
      - "costmap"
      - "hip,planner_variant=recovery"
      - "costmap,planner_variant=recovery"
      - "hip,planner_variant=global"
      - "costmap,planner_variant=global"
