# Development layouts 50-59 only: with the shipped configuration, at the replans
# before HIP's out-of-distribution "stuck" failures there were trajectories clear of every
# lethal cell, but all of them ended outside the directive region: its step (delta = eta =
# 64) outweighs phi x the costmap term (at most phi x alpha x H = 48), so the planner drove
# into a bush it had mapped. Two ways to let geometry win there: a lower step (delta 16)
# and a wider region (4 m). After 36 pairs a world (HIP, the Learner and Costmap-only all
# gained with delta 16), HIP alone on the first 60 pairs: delta 8, and delta 16 with 4 m.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_directive.yaml \
#     --out docs/results/development_directive.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,planner_variant=delta16", "costmap,planner_variant=delta16",
                 "learner,planner_variant=delta16", "hip,planner_variant=width4"]
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,planner_variant=delta8", "hip,planner_variant=delta16+width4",
                 "hip,planner_variant=delta16", "hip,planner_variant=width4"]
