#!/usr/bin/env python3
"""rostest: every node publishes /diagnostics (diagnostic_updater), and what they say
follows the stack: the planner's learner while HIP drives, stale clouds and a paused
simulation while the simulator is paused."""

import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from stack_watch import StackWatch
from std_srvs.srv import SetBool

NODES = ("husky_sim", "hip_costmap", "hip_scoring", "hip_planner")


class DiagnosticsCheck(unittest.TestCase):
    def test_every_node_reports(self):
        rospy.init_node("diagnostics_check")
        watch = StackWatch(self, "/diagnostics_check")
        latest: dict[str, DiagnosticStatus] = {}
        rospy.Subscriber(
            "/diagnostics",
            DiagnosticArray,
            lambda m: latest.update({s.name.lstrip("/"): s for s in m.status}),
            queue_size=50,
        )
        watch.drive_with_the_learner(-8.0, 8.0)

        def status(name: str, wall: float = 30.0, level=None) -> DiagnosticStatus:
            deadline = time.time() + wall
            while time.time() < deadline:
                s = latest.get(name)
                if s is not None and (level is None or s.level == level):
                    return s
                time.sleep(0.1)
            self.fail(f"no {name} status (level {level}); have {sorted(latest)}")

        def tasks_of(node: str) -> list[str]:  # a node's own statuses, "<node>: <task>"
            return [n for n in latest if n.startswith(node + ":")]

        for node in NODES:
            deadline = time.time() + 30.0
            while not tasks_of(node) and time.time() < deadline:
                time.sleep(0.1)
            self.assertTrue(tasks_of(node), f"{node} publishes no diagnostics: {sorted(latest)}")
        learner = status("hip_planner: learner", level=DiagnosticStatus.OK)
        values = {v.key: v.value for v in learner.values}
        self.assertIn("image age (s)", values)
        status("hip_scoring: model", level=DiagnosticStatus.OK)
        status("hip_costmap: clouds", level=DiagnosticStatus.OK)

        # Paused: the simulation says so and the costmap's clouds go stale.
        pause = rospy.ServiceProxy("/husky_sim/pause", SetBool)
        pause(True)
        try:
            sim = status("husky_sim: simulation", level=DiagnosticStatus.WARN)
            self.assertIn("paused", sim.message)
            stale = status("hip_costmap: clouds", level=DiagnosticStatus.ERROR)
            self.assertIn("no cloud inserted", stale.message)
        finally:
            pause(False)
        status("hip_costmap: clouds", level=DiagnosticStatus.OK)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "diagnostics_check", DiagnosticsCheck)
