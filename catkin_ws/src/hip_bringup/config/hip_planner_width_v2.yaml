# Variant of hip_planner.yaml: campaign v2's 1.19 x 0.87 m footprint with the shipped
# cost-to-go inflation, 0.5 m: the other half of `padded` (development_autumn_bisect.yaml).
footprint_width: 0.87
