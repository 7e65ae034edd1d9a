# Over hip_costmap_grass_classifier.yaml (costmap variant
# grass_classifier+grass_memory): each cell keeps the classifier's last verdict made
# within its range, so grass it freed stays free for the cost-to-go and the footprint
# once the robot has moved on or turned away; a cell is judged again whenever it is back
# in range. Without it a freed cell out of range is lethal again.
grass_memory: 1
