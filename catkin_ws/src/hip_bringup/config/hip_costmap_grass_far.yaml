# Over hip_costmap_grass_classifier.yaml with grass_threshold_95 (costmap variant
# grass_classifier+grass_threshold_95+grass_far): beyond 3.5 m of the robot (what a 2 s
# trajectory and its footprint reach) a cell is freed only below the model's own
# threshold, the one that keeps 99 % of the rigid training cells lethal, not the 95 %
# one. On development cells within 8 m the 95 % threshold frees 13-18 % of the rigid
# cells, the model's own 5 % (bench/results/grass_cells.json), and the cost-to-go reads
# a freed rigid part as a way through.
grass_near_range: 3.5               # m
grass_far_threshold: 0.016955066229988422  # P(rigid): models/grass_cells.json's threshold
