# Variant of hip_costmap.yaml (ours): the grass classifier at the model's own threshold
# (it keeps 99 % of the rigid training cells lethal; the shipped one keeps 95 %). Band
# obstacle cells within the model's range (8 m) that it calls passable, tall grass by the
# shape of the map there, leave the obstacle layer: they are neither lethal nor inflated,
# and neither the cost-to-go nor the footprint sees them. Slopes stay. The model was
# trained on labels the robot gathered itself on training layouts (models/grass_cells.md).
grass_model: grass_cells.txt   # in models/ ($HIP_MODELS_DIR); hip_costmap_node's key
grass_threshold: -1            # < 0: the model's own
