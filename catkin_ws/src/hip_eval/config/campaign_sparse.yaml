# The first campaign, on the sparse benchmark worlds: every method in and
# out of distribution, the phi sweep, the Learner's modality ablation. Its records are
# docs/results/campaign_sparse.jsonl (docs/RESULTS.md); rerun (resumable) with
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/campaign_sparse.yaml \
#     --out docs/results/campaign_sparse.jsonl
# Episode k of a world: seed first_seed + k, layout first_layout + k // per_layout
# (held out from the sparse models' training layouts 0-9), the same for every condition.
episodes: 300
first_seed: 0
first_layout: 100
per_layout: 10
groups:
  - worlds: [in_distribution_sparse, out_of_distribution_sparse]
    conditions: [random, straight, bc, costmap, learner, hip, oracle]
  - worlds: [in_distribution_sparse, out_of_distribution_sparse]  # phi 0 = learner, 0.75 = hip, 1 = costmap
    conditions: ["hip,phi=0.25", "hip,phi=0.5", "hip,phi=0.9"]
  - worlds: [in_distribution_sparse]  # the Learner with one modality
    conditions: ["learner,model=dim_rgb.pt", "learner,model=dim_depth.pt"]
