#!/usr/bin/env python3
"""rostest: in lockstep mode /clock advances 3 frames (0.1 s) per cmd_vel, no more."""

import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from rosgraph_msgs.msg import Clock


class LockstepCheck(unittest.TestCase):
    def test_clock_advances_only_with_answers(self):
        rospy.init_node("husky_sim_lockstep_check")
        latest = []
        rospy.Subscriber("/clock", Clock, lambda m: latest.append(m.clock.to_sec()))
        cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=10)
        while cmd.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        rospy.sleep(1.0)
        # Without answers the simulator waits after its first 3 frames.
        self.assertAlmostEqual(latest[-1], 3 / 30, places=6)
        for k in range(10):
            cmd.publish(Twist())
            rospy.sleep(0.2)
            self.assertAlmostEqual(latest[-1], (3 + 3 * (k + 1)) / 30, places=6)
        rospy.sleep(0.5)
        self.assertAlmostEqual(latest[-1], 33 / 30, places=6)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "husky_sim_lockstep_check", LockstepCheck)
