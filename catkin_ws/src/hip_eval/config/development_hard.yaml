# On development layouts 50-59 only (never the evaluation
# layouts), with the RGB-D model fine-tuned with hard negatives (models/dim_rgbd.md):
# the Learner against Straight, HIP, Costmap and BC beside them, and the privileged
# diagnostic (the Learner's upper bound), 100 episodes per world, every condition run
# with the same code (none copied from older records).
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_hard.yaml \
#     --out docs/results/development_hard.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: [learner, straight, costmap, hip, bc, "learner,privileged=1"]
