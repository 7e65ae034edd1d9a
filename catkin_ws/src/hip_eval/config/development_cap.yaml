# On development layouts 50-59 only (never the evaluation layouts), the shipped
# models, the geometry of development_rocks.yaml (costmap variants rocks, alpha_per_cell,
# slopes; planner variants footprint, lookahead). There HIP was level with both the
# Learner and, now, Costmap-only: among the trajectories in the directive region the
# learned term spans hundreds of nats (futures unlike any the density was trained on),
# the costmap term at most alpha x H = 64. Here -log q is capped at eta = 64 (planner
# variant cap), at phi 0.5 and 0.75.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_cap.yaml \
#     --out docs/results/development_cap.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.5,costmap_variant=rocks+alpha_per_cell+slopes,planner_variant=footprint+lookahead+cap",
                 "hip,costmap_variant=rocks+alpha_per_cell+slopes,planner_variant=footprint+lookahead+cap"]
