# Variant of hip_costmap.yaml: the costmap of the sparse campaign and of
# development_hard.jsonl. The paper's normalisation (a grid-wide softmax), no slopes, and
# the band with the best balanced accuracy (1.0-1.2 m: trunks and walls only), and no
# grass classifier (its band holds no grass).
grid_softmax: 1
max_slope: 0.0
band_min: 1.0
inscribed_radius: 0.33   # the Husky's half width: the paper's planner has no footprint
grass_model: ""
