# development_costmap_unfamiliar.yaml in the two dense worlds, where the learner knows most
# scenes (the ramp seldom reaches its top): does the variant cost goals there? The 300
# pairs a world of development_v4.yaml (seeds 0-299, layouts 50-59, 30 a layout), whose
# file holds the shipped ramp on them; named as there so that the files concatenate.
# python -m hip_eval campaign <this file> --out docs/results/development_costmap_unfamiliar_dense.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,planner_variant=padded+costmap_unfamiliar,phi=0.25"]
