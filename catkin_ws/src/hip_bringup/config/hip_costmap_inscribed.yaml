# Variant of hip_costmap.yaml: obstacles grown by the Husky's half width (costmap_2d's
# inscribed radius), as shipped before the footprint counted the body once; with the
# footprint it counts twice. For development comparisons (with planner variant ctg_uninflated).
inscribed_radius: 0.33
