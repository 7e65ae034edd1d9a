# Variant of hip_costmap.yaml (ours): the height band starts just above the Husky's
# 0.13 m ground clearance, so a rock's rim, which stops the chassis, is marked as well
# as its top (grass_lethal's 0.25 m marks only the top of a 0.35-0.6 m rock). Tall grass
# is marked as with grass_lethal (96 % against 94 % of its cells seen,
# bench/results/costmap_band_sweep.json): geometry cannot tell it from a bush.
band_min: 0.15
