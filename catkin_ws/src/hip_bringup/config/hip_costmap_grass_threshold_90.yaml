# Over hip_costmap_grass_classifier.yaml (costmap variant
# grass_classifier+grass_threshold_90): the grass classifier's threshold at the P(rigid)
# that keeps 90 % of the rigid training cells lethal, not 99 %: more grass freed, more
# rigid cells with it (models/grass_cells.json, threshold_at_rigid_kept, 0.9).
grass_threshold: 0.22873935133443074  # P(rigid)
