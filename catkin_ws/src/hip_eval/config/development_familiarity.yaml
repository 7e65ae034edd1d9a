# Adaptive phi after the familiarity fix (its features are now taken at the encoder's
# 64-px input, and the statistics refitted there), against HIP's fixed phi, on
# development layouts 50-59 only and the same start/goal pairs as
# development_phi.yaml (whose adaptive-phi records used the old 100-px features).
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_familiarity.yaml \
#     --out docs/results/development_familiarity.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: ["hip", "hip,adaptive_phi=1"]
