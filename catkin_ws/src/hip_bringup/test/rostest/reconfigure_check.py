#!/usr/bin/env python3
"""rostest: dynamic_reconfigure changes phi on a running planner (at its next replan),
refuses a change the planner's validation refuses (and says so), and switches the method
among the library methods."""

import unittest

import dynamic_reconfigure.client
import rospy
import rostest
from stack_watch import StackWatch, phi_of

from hip_eval.episode import planner_config
from hip_msgs.msg import EpisodeStatus


class ReconfigureCheck(unittest.TestCase):
    def test_phi_changes_on_a_running_planner(self):
        rospy.init_node("reconfigure_check")
        watch = StackWatch(self, "/reconfigure_check")
        client = dynamic_reconfigure.client.Client("/hip_planner", timeout=60.0)
        config = client.get_configuration(timeout=10.0)
        self.assertAlmostEqual(config["phi"], planner_config()["phi"])  # from hip_planner.yaml
        active = watch.drive_with_the_learner(-8.0, 8.0)
        self.assertTrue(config["adaptive_phi"])
        self.assertAlmostEqual(active.phi, phi_of(active), places=5)

        # phi 0.5, fixed (adaptive phi off): every replan from the next on has it.
        applied = client.update_configuration({"phi": 0.5, "adaptive_phi": False})
        self.assertAlmostEqual(applied["phi"], 0.5)
        self.assertFalse(applied["adaptive_phi"])
        watch.statuses.clear()
        changed = watch.wait_for(
            lambda s: s.state == EpisodeStatus.ACTIVE and abs(s.phi - 0.5) < 1e-5
            and s.learner_available,
            "a replan with phi 0.5",
        )  # fmt: skip
        self.assertEqual(changed.method, "hip")
        self.assertAlmostEqual(rospy.get_param("/hip_planner/phi"), 0.5)

        # Refused as the YAML would be (unfamiliarity_low above unfamiliarity_high): the
        # config comes back as it was, and the planner drives on with it.
        refused = client.update_configuration({"unfamiliarity_low": 3.0})
        self.assertAlmostEqual(refused["unfamiliarity_low"], 1.0)
        self.assertAlmostEqual(refused["phi"], 0.5)
        self.assertAlmostEqual(rospy.get_param("/hip_planner/unfamiliarity_low"), 1.0)

        # Costmap-only from now on.
        client.update_configuration({"method": "costmap"})
        watch.statuses.clear()
        costmap = watch.wait_for(
            lambda s: s.method == "costmap" and s.replans > changed.replans, "a costmap replan"
        )
        self.assertAlmostEqual(costmap.phi, 1.0, places=5)
        done = watch.wait_for(lambda s: s.state != EpisodeStatus.ACTIVE, "the end", 240.0)
        self.assertEqual(done.state, EpisodeStatus.SUCCEEDED, done.message)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "reconfigure_check", ReconfigureCheck)
