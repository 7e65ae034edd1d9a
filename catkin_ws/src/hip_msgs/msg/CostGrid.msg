# The normalised geometric cost C_costmap(x, y) the planner reads (paper section III,
# "Implementing geometric costmaps"), published by hip_costmap_node.
#
# header.frame_id  the frame of the grid origin (normally "odom")
# info             resolution (m/cell), width/height (cells) and the pose of cell (0, 0)'s
#                  corner in header.frame_id, as in nav_msgs/OccupancyGrid
std_msgs/Header header
nav_msgs/MapMetaData info
# width*height costs, row-major starting at cell (0, 0), x fastest; dimensionless cost per
# position, 0 <= cost <= max_cost. Unknown cells carry `unknown_cost`.
float32[] data
# The largest value any cell can take (alpha, 6.4 by default: eta / H).
float32 max_cost
# The cost given to cells that no LiDAR ray has observed.
float32 unknown_cost
# costmap_2d's C' behind `data` (254 lethal, 253 within the robot's inscribed radius, then
# inflation down to 0 free, 255 unknown), same layout; the planner's cost-to-go reads which
# cells the robot cannot enter from it. Empty: not sent.
uint8[] raw_cost
