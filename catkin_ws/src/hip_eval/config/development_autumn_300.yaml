# Where campaign v3 lost the autumn goals campaign v2 reached (bisecting the commits
# between them): the shipped HIP on 300 pairs of the autumn world's development layouts
# 50-59 (30 a layout; 100 pairs could not place an 8-goal loss). Run by each commit
# tested, from a worktree of it, into a file of its own:
# python -m hip_eval campaign <this file> --out docs/results/development_autumn_300_<commit>.jsonl
episodes: 300
first_seed: 0
first_layout: 50
per_layout: 30
groups:
  - worlds: [in_distribution_autumn]
    conditions: [hip]
