# Variant of hip_planner.yaml: the shipped 1.19 x 1.00 m footprint with campaign v2's
# cost-to-go inflation, 0.435 m (half v2's 0.87 m width): which of the two halves of
# `padded` won back campaign v3's autumn loss (development_autumn_bisect.yaml).
cost_to_go_inflation: 0.435
