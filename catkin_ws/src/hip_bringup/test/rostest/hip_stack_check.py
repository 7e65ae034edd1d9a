#!/usr/bin/env python3
"""rostest: the full stack refuses a goal outside the geofence, accepts one inside,
replans at 1 Hz, survives losing the learner."""

import time
import unittest

import rosnode
import rospy
import rostest
from nav_msgs.msg import Path
from stack_watch import StackWatch, phi_of
from std_srvs.srv import SetBool

from hip_eval.episode import planner_config
from hip_msgs.msg import EpisodeStatus


class HipStackCheck(unittest.TestCase):
    def test_goal_learner_loss_and_arrival(self):
        rospy.init_node("hip_stack_check")
        watch = StackWatch(self, "/hip_stack_check")
        statuses, wait_for = watch.statuses, watch.wait_for
        plans = []
        rospy.Subscriber("/hip_planner/plan", Path, lambda m: plans.append(m.header.stamp.to_sec()))

        # rviz's 2D Nav Goal, first one outside the tiny world's geofence (x, y in
        # [-10, 10]): refused at once.
        rospy.sleep(1.0)
        watch.send_goal(12.0, -8.0)
        refused = wait_for(lambda s: s.state == EpisodeStatus.FAILED, "the refusal", 60.0)
        self.assertEqual(refused.failure, EpisodeStatus.UNREACHABLE)
        self.assertIn("outside the geofence", refused.message)
        # Then one 11 m ahead of the start.
        statuses.clear()
        watch.send_goal(3.0, -8.0)
        active = wait_for(
            lambda s: s.state == EpisodeStatus.ACTIVE and s.replans >= 3 and s.learner_available,
            "three hybrid replans",
        )
        # Every replan asked the learner and had its answer in time, the first one too
        # (it used to be costmap-only: a client made before the service existed), and
        # the next ones (the model's warm-up used to run past the timeout).
        early = [s for s in statuses if s.state == EpisodeStatus.ACTIVE and s.replans >= 1]
        missed = [(s.replans, s.message) for s in early if not s.learner_available]
        self.assertFalse(missed, "replans without the learner")
        self.assertEqual(active.method, "hip")
        self.assertAlmostEqual(rospy.get_param("/hip_planner/phi"), planner_config()["phi"])
        self.assertTrue(rospy.get_param("/hip_planner/adaptive_phi"))  # shipped on
        self.assertAlmostEqual(active.phi, phi_of(active), places=5)
        self.assertLess(abs(active.goal.x - 11.0), 0.1)  # in odom, which starts at the start
        # Replans at 1 Hz of simulated time.
        self.assertGreaterEqual(len(plans), 3)
        gaps = [b - a for a, b in zip(plans, plans[1:], strict=False)]
        self.assertTrue(all(abs(g - 1.0) < 0.15 for g in gaps), gaps)

        # Kill the learner with the simulator paused, so that the robot is still on its way.
        pause = rospy.ServiceProxy("/husky_sim/pause", SetBool)
        pause(True)
        rosnode.kill_nodes(["/hip_scoring"])
        while "/hip_scoring" in rosnode.get_node_names():
            time.sleep(0.1)  # wall time: simulated time stands still while paused
        pause(False)
        degraded = wait_for(
            lambda s: s.state == EpisodeStatus.ACTIVE and not s.learner_available,
            "the costmap-only fallback",
        )
        self.assertIn("scoring service", degraded.message)
        self.assertAlmostEqual(degraded.phi, 1.0, places=5)
        done = wait_for(lambda s: s.state != EpisodeStatus.ACTIVE, "the end of the episode", 240.0)
        self.assertEqual(done.state, EpisodeStatus.SUCCEEDED, done.message)
        self.assertLess(done.distance_to_goal, 1.0)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "hip_stack_check", HipStackCheck)
