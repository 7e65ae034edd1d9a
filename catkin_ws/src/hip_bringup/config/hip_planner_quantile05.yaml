# Variant of hip_planner.yaml: the admissibility rule at the median, as shipped up to
# campaign v7 (a lethal trajectory must be as likely to the learner as half of the least
# lethal ones). HIP records of campaign v7 and earlier, with no planner variant, replay
# with it.
admissible_quantile: 0.5
