# The learner's say in the cost-to-go (planner variant learned_ctg: the cells the rule
# lets a liked trajectory through are free for it), with the model and with the
# privileged learned term (hip_eval.privileged), on the 300 pairs a dense world of
# development_costmap_unfamiliar_dense.yaml, whose file holds the shipped HIP on them
# (and development_privileged_hip.jsonl the privileged HIP without the variant).
# python -m hip_eval campaign <this file> --out docs/results/development_learned_ctg.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.25,planner_variant=learned_ctg",
                 "hip,phi=0.25,planner_variant=learned_ctg,privileged=1"]
