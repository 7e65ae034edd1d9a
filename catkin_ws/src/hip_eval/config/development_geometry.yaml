# A first measurement on development layouts 50-59 only (never the
# evaluation layouts), with the shipped models and the code of development_hard.yaml:
# does a costmap priced on the learned term's scale (a lethal cell costs alpha =
# eta/H = 6.4, hip_costmap_alpha_per_cell.yaml) make HIP differ from the Learner in
# the dense worlds? Learner, Costmap and HIP with the paper's pricing are
# development_hard.jsonl's (same start/goal pairs).
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_geometry.yaml \
#     --out docs/results/development_geometry.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["costmap,costmap_variant=alpha_per_cell", "hip,costmap_variant=alpha_per_cell",
                 "hip,phi=0.9,costmap_variant=alpha_per_cell"]
