# Where adaptive phi (from 0.25, shipped since campaign v5) should reach the costmap's
# weights: campaign v5's autumn world lost 12 goals to the ramp from 0.75, while the 300
# autumn development pairs had the two level (199 / 199). A ramp to phi 1 (in place of
# 0.95), and one that reaches 0.95 at unfamiliarity 1.5 (in place of 2: `steep`), on the
# same 300 pairs a world as development_v4.yaml (seeds 0-299, layouts 50-59, 30 a layout),
# named as there (`padded` is the shipped footprint) so that the files concatenate:
# development_v4.jsonl holds the shipped ramp ("hip,phi=0.25,planner_variant=padded,
# adaptive_phi=1") in all three worlds, development_unfamiliar.jsonl the ramp to 1 in autumn.
# python -m hip_eval campaign <this file> --out docs/results/development_ramp.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions: ["hip,planner_variant=padded+steep,phi=0.25"]
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip,planner_variant=padded+steep,phi=0.25",
                 "hip,planner_variant=padded,phi=0.25,phi_unfamiliar=1"]
