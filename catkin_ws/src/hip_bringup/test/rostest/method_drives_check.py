#!/usr/bin/env python3
"""rostest: the planner, given a goal 10 m ahead, replans with its learner and drives.

~cmd_vel_topic: where the robot's commands go; ~method: the method expected in the
status. Used by robot_launch.test (a Husky's topic names) and bc_stack.test.
"""

import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist

from hip_msgs.msg import EpisodeStatus


class MethodDrivesCheck(unittest.TestCase):
    def test_replans_with_the_learner_drive_the_robot(self):
        rospy.init_node("method_drives_check")
        method = rospy.get_param("~method", "hip")
        statuses, commands = [], []
        rospy.Subscriber("/hip_planner/status", EpisodeStatus, statuses.append)
        rospy.Subscriber(rospy.get_param("~cmd_vel_topic", "/cmd_vel"), Twist, commands.append)
        goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        goal = PoseStamped()
        goal.header.frame_id = "odom"
        goal.pose.position.x = 10.0
        goal.pose.orientation.w = 1.0

        def driving(s):
            return s.state == EpisodeStatus.ACTIVE and s.replans >= 3 and s.learner_available

        deadline = time.time() + 150.0
        while time.time() < deadline:
            if not statuses:
                goal_pub.publish(goal)  # until the planner has it (it starts with the learner)
            if any(driving(s) for s in list(statuses)):
                break
            time.sleep(0.5)
        self.assertTrue(statuses, "no status from the planner")
        # Every status counts, not only the one seen at a poll: BC replans at 5 Hz and
        # may end its episode (a collision) between two polls 0.5 s apart.
        s = next((s for s in list(statuses) if driving(s)), statuses[-1])
        self.assertEqual(s.state, EpisodeStatus.ACTIVE, s.message)
        self.assertTrue(s.learner_available, s.message)
        self.assertGreaterEqual(s.replans, 3)
        self.assertEqual(s.method, method)
        self.assertTrue(any(c.linear.x > 0.1 for c in commands), "the robot was never driven")


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "method_drives_check", MethodDrivesCheck)
