# On development layouts 50-59 only (never the evaluation layouts):
# does the retrained imitative model drive? The Learner against Straight (the bar it
# must clear), with HIP and Costmap beside them, 100 episodes per world.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_learner.yaml \
#     --out docs/results/development_learner.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions: [learner, straight, costmap, hip]
