# Variant of hip_costmap.yaml (ours): the grass classifier out to 15 m, not 8 m
# (models/grass_cells_15.md: the same labels, collected within 15 m), at the threshold that
# keeps 95 % of its rigid training cells lethal (models/grass_cells_15.json,
# threshold_at_rigid_kept). Beyond 8 m most of what the privileged grid clears is still
# lethal with the 8 m model (bench/results/grass_residual.json), and the cost-to-go reads it.
grass_model: grass_cells_15.txt   # in models/ ($HIP_MODELS_DIR)
grass_threshold: 0.06240897809514599  # P(rigid)
