# A change of appearance (docs/LEARNER.md, "Photometric augmentation"): the shipped model
# and the one fine-tuned from it with photometric augmentation, in the in-distribution
# world and in the same world in autumn colours (in_distribution_autumn.yaml: the same
# parts, layout for layout), on development layouts 50-59 only. Costmap-only sees the
# same in both worlds (LiDAR has no colour): its two rows must agree.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_appearance.yaml \
#     --out docs/results/development_appearance.jsonl [--groups 1]
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  # 1: the shipped model
  - worlds: [in_distribution, in_distribution_autumn]
    conditions: ["learner", "hip", "costmap", "hip,adaptive_phi=1"]
  # 2: the photometric model
  - worlds: [in_distribution, in_distribution_autumn]
    conditions:
      - "learner,model=dim_rgbd_photometric.pt"
      - "hip,model=dim_rgbd_photometric.pt"
      - "hip,model=dim_rgbd_photometric.pt,adaptive_phi=1"
