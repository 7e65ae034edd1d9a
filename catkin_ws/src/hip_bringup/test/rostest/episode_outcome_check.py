#!/usr/bin/env python3
"""rostest: one episode of ~method ends in ~state (SUCCEEDED or FAILED) within its time limit.

For FAILED, a collision heuristic must be the reason (stuck, trapped, capsized).
"""

import time
import unittest

import rospy
import rostest

from hip_msgs.msg import EpisodeStatus


class EpisodeOutcomeCheck(unittest.TestCase):
    def test_outcome(self):
        rospy.init_node("episode_outcome_check")
        method = rospy.get_param("~method")
        state = getattr(EpisodeStatus, rospy.get_param("~state"))
        statuses = []
        rospy.Subscriber("/hip_planner/status", EpisodeStatus, statuses.append)
        deadline = time.time() + 130.0
        while time.time() < deadline:
            if statuses and statuses[-1].state in (EpisodeStatus.SUCCEEDED, EpisodeStatus.FAILED):
                break
            time.sleep(0.2)
        self.assertTrue(statuses, "no status from the planner")
        end = statuses[-1]
        self.assertEqual(end.method, method)
        self.assertEqual(end.state, state, f"{end.message} at {end.distance_to_goal:.1f} m")
        if state == EpisodeStatus.SUCCEEDED:
            self.assertLess(end.distance_to_goal, 1.0)
            # Around the 4 m wall, not through it: longer than the 8 m straight line.
            self.assertGreater(end.path_length, 8.5)
        else:
            self.assertIn(
                end.failure, (EpisodeStatus.STUCK, EpisodeStatus.TRAPPED, EpisodeStatus.CAPSIZED)
            )


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "episode_outcome_check", EpisodeOutcomeCheck)
