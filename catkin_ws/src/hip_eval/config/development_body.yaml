# Mapped collisions (bench/contact_study.py found most of them at the robot's sides,
# with every trajectory through lethal cells): the body's footprint and the rule's
# reference, on development layouts 50-59 only. The records of "hip" and "costmap" ran
# at c706803 and fabfd24, when hip_planner.yaml had the 1.19 x 0.87 m footprint (today's
# planner_variant=padded; since 939f445 it ships body05's values, so those two rerun
# otherwise now); `body` is the simulated Husky's 0.99 x 0.90 m collision body padded by
# 0.1 m; `strict` the 0.75 quantile.
# python -m hip_eval campaign catkin_ws/src/hip_eval/config/development_body.yaml \
#     --out docs/results/development_body.jsonl
episodes: 100
first_seed: 0
first_layout: 50
per_layout: 10
groups:
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip"
      - "hip,planner_variant=body"
      - "hip,planner_variant=body+strict"
      - "costmap"
      - "costmap,planner_variant=body"
  # Then (`body05`): the same body padded 0.05 m across.
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,planner_variant=body05"
      - "costmap,planner_variant=body05"
  # Then (`early`, with the shipped 1.19 x 1.00 m footprint): trapped ends most failures,
  # many at 10-12 s after one recovery attempt; no progress triggers sooner.
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,planner_variant=early"
      - "costmap,planner_variant=early"
  # Then (`clearance`, a costmap variant): most first mapped collisions begin boxed in,
  # every trajectory through lethal cells; a cost for passing near obstacles.
  - worlds: [in_distribution, out_of_distribution]
    conditions:
      - "hip,costmap_variant=clearance"
      - "costmap,costmap_variant=clearance"
