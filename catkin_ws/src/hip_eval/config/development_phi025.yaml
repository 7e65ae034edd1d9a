# Adaptive phi from 0.25 against the shipped ramp from 0.75 on 300 more development pairs a
# dense world (layouts 50-59, 30 a layout, seeds 300-599): development_v4.yaml's 300
# pairs favoured 0.25 short of chance (235 / 201 against 227 / 187), and campaign v4's
# sweep (evaluation layouts, where nothing is decided) favoured the fixed 0.25 too.
# Named as in development_v4.yaml (`padded` is the shipped footprint), so the two files
# concatenate into 600 pairs a world.
# python -m hip_eval campaign <this file> --out docs/results/development_phi025.jsonl
episodes: 300
first_seed: 300
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,planner_variant=padded", "hip,planner_variant=padded,phi=0.25"]
