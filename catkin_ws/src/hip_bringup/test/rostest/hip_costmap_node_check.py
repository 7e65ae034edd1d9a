#!/usr/bin/env python3
"""rostest: hip_costmap_node publishes a grid that marks a known tree, and a finite cost;
after a simulator reset (the odom frame restarts elsewhere) it forgets the old map."""

import math
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid

from hip_msgs.msg import CostGrid
from hip_msgs.srv import ResetEpisode

TREE = (5.0, 3.0)  # tiny.yaml: trunk radius 0.25 m; the robot starts at the origin


def cell_values(grid, x, y, radius):
    info = grid.info
    values = []
    for j in range(info.height):
        cy = info.origin.position.y + (j + 0.5) * info.resolution
        if abs(cy - y) > radius:
            continue
        for i in range(info.width):
            cx = info.origin.position.x + (i + 0.5) * info.resolution
            if math.hypot(cx - x, cy - y) <= radius:
                values.append(grid.data[j * info.width + i])
    return values


class CostmapNodeCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("hip_costmap_node_check")

    def test_grid_marks_the_tree(self):
        grid = rospy.wait_for_message("/hip_costmap/grid", OccupancyGrid, timeout=30.0)
        self.assertEqual(grid.header.frame_id, "odom")
        self.assertAlmostEqual(grid.info.resolution, 0.1, places=5)
        self.assertEqual(grid.info.width * grid.info.height, len(grid.data))
        self.assertIn(100, cell_values(grid, *TREE, radius=0.3))  # lethal at the trunk
        self.assertNotIn(100, cell_values(grid, 2.0, -2.0, radius=0.5))  # open ground
        self.assertIn(-1, grid.data)  # unknown beyond the LiDAR's reach

    def test_cost_grid_is_finite_and_bounded(self):
        cost = rospy.wait_for_message("/hip_costmap/cost", CostGrid, timeout=30.0)
        self.assertAlmostEqual(cost.max_cost, 6.4, places=5)
        self.assertEqual(len(cost.data), cost.info.width * cost.info.height)
        self.assertTrue(all(math.isfinite(c) and 0.0 <= c <= cost.max_cost for c in cost.data))

    def test_reset_forgets_the_old_map(self):
        grid = rospy.wait_for_message("/hip_costmap/grid", OccupancyGrid, timeout=30.0)
        self.assertIn(100, cell_values(grid, *TREE, radius=0.3))
        # Restart at map (-8, 0) facing +x: odom (5, 3) is now map (-3, 3), open ground.
        # A costmap that kept its voxels would still mark the tree there.
        rospy.wait_for_service("/husky_sim/reset", timeout=10.0)
        reply = rospy.ServiceProxy("/husky_sim/reset", ResetEpisode)(
            seed=1, use_pose=True, x=-8.0, y=0.0, yaw=0.0
        )
        self.assertTrue(reply.success, reply.message)
        after = rospy.Time.now() + rospy.Duration(1.0)
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        while rospy.Time.now() < deadline:
            grid = rospy.wait_for_message("/hip_costmap/grid", OccupancyGrid, timeout=30.0)
            if grid.header.stamp > after:
                break
        self.assertGreater(grid.header.stamp, after, "no grid after the reset")
        self.assertNotIn(100, cell_values(grid, *TREE, radius=0.5))
        # ... and the new map is being built: the ground around the robot is seen.
        self.assertIn(0, cell_values(grid, 3.0, 0.0, radius=0.5))


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "hip_costmap_node_check", CostmapNodeCheck)
