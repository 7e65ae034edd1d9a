# The paper's experiments on the dense benchmark worlds: every method in and out of
# distribution, the phi sweep, the Learner's modality ablation. `make eval` runs it
# (resumable) into docs/results/campaign.jsonl. Run it once, with frozen code and
# models; campaign_sparse.yaml is the same on the sparse worlds.
# Episode k of a world: seed first_seed + k, layout first_layout + k // per_layout
# (apart from training layouts 0-9 and development layouts 50-59), the same for
# every condition.
episodes: 300
first_seed: 0
first_layout: 100
per_layout: 10
groups:
  # 1: the hybrid against its parts (make eval GROUPS=1 runs it first)
  - worlds: [in_distribution, out_of_distribution]
    conditions: [hip, learner, costmap]
  - worlds: [in_distribution, out_of_distribution]  # the paper's oracle, and ours (slopes too)
    conditions: [random, straight, bc, oracle, "oracle,oracle_max_slope=34.4"]
  - worlds: [in_distribution, out_of_distribution]  # phi 0 = learner, 0.75 = hip, 1 = costmap
    conditions: ["hip,phi=0.25", "hip,phi=0.5", "hip,phi=0.9",
                 "hip,adaptive_phi=1",  # phi 0.75 rising to 0.95 with the learner's unfamiliarity
                 # eq. 1 as the paper writes it, with the sparse campaign's costmap
                 "hip,planner_variant=paper,costmap_variant=paper"]
  - worlds: [in_distribution]  # the Learner with one modality
    conditions: ["learner,model=dim_rgb.pt", "learner,model=dim_depth.pt"]
  - worlds: [in_distribution_sparse, out_of_distribution_sparse]  # the first benchmark, again
    conditions: [hip, learner, costmap, straight, oracle]
  - worlds: [in_distribution_autumn]  # a change of appearance: other colours, same parts
    conditions: [hip, learner, costmap, straight, oracle, "oracle,oracle_max_slope=34.4",
                 "hip,adaptive_phi=1"]
