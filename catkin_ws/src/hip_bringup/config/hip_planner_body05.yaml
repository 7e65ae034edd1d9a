# Variant of hip_planner.yaml: the simulated Husky's collision body (0.99 x 0.90 m, as
# hip_planner_body.yaml) padded by 0.1 m along and 0.05 m across; the cost-to-go grown by
# its half width. Shipped from 939f445 until the autumn bisect (development_autumn_bisect.yaml):
# campaign v3's records replay with it.
footprint_length: 1.19
footprint_width: 1.00
cost_to_go_inflation: 0.5
