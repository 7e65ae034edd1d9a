# On development layouts 50-59 only (never the evaluation layouts): the
# RGB-D model fine-tuned with counterfactual negatives (models/dim_rgbd.md). The Learner
# against Straight, HIP and Costmap beside them, and the privileged diagnostic (the
# Learner's upper bound), 100 episodes per world. Straight's and Costmap's episodes do
# not depend on the model: the results file starts from development_learner.jsonl's.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_negatives.yaml \
#     --out docs/results/development_negatives.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: [learner, straight, costmap, hip, "learner,privileged=1"]
