# Variant of hip_planner.yaml as development_padded.yaml measured it: the footprint padded
# by 0.1 m on every side; the shipped values until development_body.yaml and again since
# development_autumn_bisect.yaml (kept so that the records between replay). The A200's own
# outline padded: the footprint for a real Husky.
footprint_length: 1.19
footprint_width: 0.87
cost_to_go_inflation: 0.435
