# On development layouts 50-59 only (never the evaluation layouts),
# the shipped models: Costmap-only and HIP with the directive region aimed along the
# costmap's cost-to-go (cost_to_go_lookahead, m; hip_planner/cost_to_go.hpp), and HIP
# with its progress term as well (cost_to_go_weight). The Learner, Costmap and HIP
# with the paper's directive are development_hard.jsonl's (same start/goal pairs).
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_cost_to_go.yaml \
#     --out docs/results/development_cost_to_go.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["costmap,cost_to_go_lookahead=4.5", "hip,cost_to_go_lookahead=4.5",
                 "hip,cost_to_go_lookahead=4.5,cost_to_go_weight=1"]
