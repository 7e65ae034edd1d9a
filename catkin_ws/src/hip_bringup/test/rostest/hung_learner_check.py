#!/usr/bin/env python3
"""rostest: a suspended (not dead) scoring node must not freeze the planner."""

import os
import signal
import time
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist

from hip_msgs.msg import EpisodeStatus

SUSPENDED_S = 7.0  # wall seconds the scoring node is stopped
WALL_TIMEOUT_S = 3.0  # hip_planner.yaml learner_wall_timeout


def pid_of(node: str) -> int:
    uri = rosnode.get_api_uri(rosgraph.Master("/hung_learner_check"), node)
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/hung_learner_check")
    if code != 1:
        raise RuntimeError(f"no pid for {node}")
    return pid


class HungLearnerCheck(unittest.TestCase):
    def test_cmd_vel_flows_while_the_learner_hangs(self):
        rospy.init_node("hung_learner_check")
        statuses, commands = [], []
        rospy.Subscriber("/hip_planner/status", EpisodeStatus, statuses.append)
        rospy.Subscriber("/cmd_vel", Twist, lambda m: commands.append(time.time()))
        goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)

        def wait_for(predicate, what, wall=120.0):
            deadline = time.time() + wall
            while time.time() < deadline and not rospy.is_shutdown():
                if statuses and predicate(statuses[-1]):
                    return statuses[-1]
                time.sleep(0.05)
            self.fail(f"timed out waiting for {what}; last: {statuses[-1] if statuses else None}")

        rospy.sleep(1.0)
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.pose.position.x, goal.pose.position.y = -8.0, 8.0  # 16 m to the left
        goal.pose.orientation.w = 1.0
        goal_pub.publish(goal)
        wait_for(
            lambda s: s.state == EpisodeStatus.ACTIVE and s.replans >= 3 and s.learner_available,
            "three hybrid replans",
        )
        pid = pid_of("/hip_scoring")
        os.kill(pid, signal.SIGSTOP)
        try:
            start = time.time()
            sim_start = rospy.get_time()
            time.sleep(SUSPENDED_S)
            sim_advanced = rospy.get_time() - sim_start
            during = [t for t in commands if t >= start]
            gaps = [b - a for a, b in zip(during, during[1:], strict=False)]
            late = [s for s in statuses if s.header.stamp.to_sec() >= sim_start]
        finally:
            os.kill(pid, signal.SIGCONT)
        # Before the fix cmd_vel stopped for as long as the node was suspended (one
        # 8.4 s cycle for 10 s): now the planner waits once, learner_wall_timeout (in
        # lockstep the ROS clock stands still meanwhile), then plans costmap-only.
        self.assertGreater(len(during), 10, "cmd_vel stopped while the learner hung")
        self.assertLess(max(gaps), WALL_TIMEOUT_S + 1.0, f"cmd_vel paused for {max(gaps):.1f} s")
        self.assertGreater(sim_advanced, 1.0, "the lockstep simulation stalled")
        degraded = [s for s in late if s.state == EpisodeStatus.ACTIVE and not s.learner_available]
        self.assertTrue(degraded, "no status said the learner was away")
        self.assertIn("scoring service", degraded[-1].message)
        replans = degraded[-1].replans
        wait_for(lambda s: s.learner_available and s.replans > replans, "the learner back")
        done = wait_for(lambda s: s.state != EpisodeStatus.ACTIVE, "the end of the episode", 240.0)
        self.assertEqual(done.state, EpisodeStatus.SUCCEEDED, done.message)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "hung_learner_check", HungLearnerCheck)
