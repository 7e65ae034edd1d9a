# A follow-up (sparse worlds) on development layouts 50-59 only (never the evaluation layouts):
# does a costmap priced on the learned term's scale (a lethal cell costs alpha =
# eta/H = 6.4, hip_costmap_alpha_per_cell.yaml) make HIP differ from the Learner?
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_alpha_per_cell.yaml \
#     --out docs/results/development_alpha_per_cell.jsonl
episodes: 50
first_seed: 0
first_layout: 50
per_layout: 5
groups:
  - worlds: [in_distribution_sparse, out_of_distribution_sparse]
    conditions: [learner, costmap, hip, "hip,costmap_variant=alpha_per_cell",
                 "hip,phi=0.5,costmap_variant=alpha_per_cell",
                 "hip,phi=0.9,costmap_variant=alpha_per_cell"]
