#!/usr/bin/env python3
"""rostest: hip_costmap_node with the grass classifier keeps the tiny world's rigid parts
lethal and publishes the cells it let through; a node whose model file is missing runs
without it (every band cell an obstacle) and says why."""

import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from hip_costmap_node_check import cell_values
from nav_msgs.msg import OccupancyGrid

RIGID = {"tree": (5.0, 3.0, 0.3), "bush": (4.0, 0.0, 0.5), "wall": (0.0, 6.0, 0.3)}  # tiny.yaml


class GrassClassifierCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("hip_costmap_grass_check")
        # One subscriber for the whole check, keeping each status by name: two nodes
        # publish on /diagnostics, and a fresh subscriber's first message is often the
        # same node's each time (the one it connects to first), so waiting for single
        # messages could miss the other node for as long as one waited.
        cls.statuses = {}
        cls.diagnostics = rospy.Subscriber("/diagnostics", DiagnosticArray, cls.keep)

    @classmethod
    def keep(cls, array: DiagnosticArray) -> None:
        for status in array.status:
            cls.statuses[status.name.lstrip("/")] = status

    def grass_status(self, node: str) -> DiagnosticStatus:
        """The node's "grass classifier" status on /diagnostics (60 s of wall time: the
        simulation may run faster, and under load the nodes start late)."""
        deadline = time.time() + 60.0
        while time.time() < deadline:
            status = self.statuses.get(f"{node}: grass classifier")
            if status is not None:
                return status
            time.sleep(0.1)
        self.fail(f"no grass classifier status from {node}")

    def test_rigid_parts_stay_lethal_and_the_passable_cells_are_published(self):
        grid = rospy.wait_for_message("/hip_costmap/grid", OccupancyGrid, timeout=30.0)
        for name, (x, y, r) in RIGID.items():
            self.assertIn(100, cell_values(grid, x, y, radius=r), name)
        passable = rospy.wait_for_message("/hip_costmap/passable", OccupancyGrid, timeout=30.0)
        self.assertEqual(passable.info.width, grid.info.width)
        self.assertEqual(len(passable.data), len(grid.data))
        self.assertTrue(set(passable.data) <= {0, 100})
        for name, (x, y, _) in RIGID.items():  # what it let through is not a rigid part
            self.assertNotIn(100, cell_values(passable, x, y, radius=0.1), name)

    def test_a_missing_model_is_named_and_the_node_runs_without_it(self):
        grid = rospy.wait_for_message("/hip_costmap_no_model/grid", OccupancyGrid, timeout=30.0)
        self.assertIn(100, cell_values(grid, *RIGID["tree"][:2], radius=0.3))
        status = self.grass_status("hip_costmap_no_model")
        self.assertEqual(status.level, DiagnosticStatus.ERROR)
        self.assertIn("/nonexistent/grass_cells.txt", status.message)
        self.assertIn("cannot open", status.message)
        self.assertEqual(self.grass_status("hip_costmap").level, DiagnosticStatus.OK)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "hip_costmap_grass_check", GrassClassifierCheck)
