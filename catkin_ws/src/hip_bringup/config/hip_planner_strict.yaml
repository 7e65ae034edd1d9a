# Variant of hip_planner.yaml: a stricter admissibility rule, a lethal trajectory must be
# as likely to the learner as three in four of the least lethal ones. For development
# comparisons (development_body.yaml).
admissible_quantile: 0.75
