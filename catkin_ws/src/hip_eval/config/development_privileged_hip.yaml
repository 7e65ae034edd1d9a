# The shipped HIP with a learned term that also knows every rigid part from the
# simulator (hip_eval.privileged): how many of the dense worlds' development goals a
# learner that told bushes and rocks from grass perfectly would buy. A diagnostic,
# never a method. The 300 pairs a world of development_costmap_unfamiliar_dense.yaml,
# whose file holds the shipped HIP on them.
# python -m hip_eval campaign <this file> --out docs/results/development_privileged_hip.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,phi=0.25,privileged=1"]
