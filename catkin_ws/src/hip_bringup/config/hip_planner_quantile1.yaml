# Variant of hip_planner.yaml: the strictest form of the admissibility rule. A trajectory
# through more lethal positions than the least any passes is admissible only when the
# learner scores it at least as high as every least-lethal one (q = 1: their maximum).
# Shipped since campaign v7 (hip_planner.yaml); kept so that the development records of
# development_grass_quantile1*.yaml keep their names.
admissible_quantile: 1.0
