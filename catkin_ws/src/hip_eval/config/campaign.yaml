# The paper's experiments (issue 7): every method in and out of distribution, the
# phi sweep, the Learner's modality ablation. `make eval` runs it (resumable).
# Episode k of a world: seed first_seed + k, layout first_layout + k // per_layout
# (held out from training, layouts 0-9), the same for every condition.
episodes: 300
first_seed: 0
first_layout: 100
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: [random, straight, bc, costmap, learner, hip, oracle]
  - worlds: [in_distribution, out_of_distribution]  # phi 0 = learner, 0.75 = hip, 1 = costmap
    conditions: ["hip,phi=0.25", "hip,phi=0.5", "hip,phi=0.9"]
  - worlds: [in_distribution]  # the Learner with one modality
    conditions: ["learner,model=dim_rgb.pt", "learner,model=dim_depth.pt"]
