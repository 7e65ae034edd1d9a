#!/usr/bin/env python3
"""rostest: a suspended (not dead) scoring node must not freeze the planner, however long
it hangs (~suspended wall seconds). Run in lockstep and in real time, for 7 s and for
25 s (hung_learner*.test)."""

import os
import signal
import time
import unittest

import rospy
import rostest
from stack_watch import StackWatch

from hip_msgs.msg import EpisodeStatus

WALL_TIMEOUT_S = 3.0  # hip_planner.yaml learner_wall_timeout


class HungLearnerCheck(unittest.TestCase):
    def test_cmd_vel_flows_while_the_learner_hangs(self):
        rospy.init_node("hung_learner_check")
        suspended = rospy.get_param("~suspended", 7.0)  # wall seconds the node is stopped
        watch = StackWatch(self, "/hung_learner_check")
        watch.drive_with_the_learner(-8.0, 8.0)  # 16 m to the left of the start
        pid = watch.pid_of("/hip_scoring")
        self.assertIsNotNone(pid)
        os.kill(pid, signal.SIGSTOP)
        try:
            start = time.time()
            sim_start = rospy.get_time()
            time.sleep(suspended)
            sim_advanced = rospy.get_time() - sim_start
            during = [t for t in watch.commands if t >= start]
            gaps = [b - a for a, b in zip(during, during[1:], strict=False)]
            late = [s for s in watch.statuses if s.header.stamp.to_sec() >= sim_start]
        finally:
            os.kill(pid, signal.SIGCONT)
        # Before the fix cmd_vel stopped for as long as the node was suspended (one
        # 8.4 s cycle for 10 s): now the planner waits once, learner_wall_timeout at most
        # (in lockstep the ROS clock stands still meanwhile), then plans costmap-only.
        # (And for longer hangs cmd_vel stopped again after ~6 s, 19 s of a 25 s hang:
        # each replan probed the hung node until its listen backlog was full.)
        self.assertGreater(len(during), 5 * suspended, "cmd_vel stopped while the learner hung")
        self.assertLess(max(gaps), WALL_TIMEOUT_S + 1.0, f"cmd_vel paused for {max(gaps):.1f} s")
        self.assertGreater(sim_advanced, 1.0, "the simulation stalled")
        degraded = [s for s in late if s.state == EpisodeStatus.ACTIVE and not s.learner_available]
        self.assertTrue(degraded, "no status said the learner was away")
        self.assertIn("scoring service", degraded[-1].message)
        self.assertGreater(len(late), suspended / 2, "the status stopped while the learner hung")
        if watch.statuses[-1].state == EpisodeStatus.ACTIVE:
            replans = degraded[-1].replans
            watch.wait_for(
                lambda s: s.learner_available and s.replans > replans, "the learner back"
            )
            done = watch.wait_for(lambda s: s.state != EpisodeStatus.ACTIVE, "the end", 240.0)
            self.assertEqual(done.state, EpisodeStatus.SUCCEEDED, done.message)
        else:  # a long hang: the goal was reached costmap-only; the learner back for the next
            self.assertEqual(watch.statuses[-1].state, EpisodeStatus.SUCCEEDED)
            watch.send_goal(-8.0, -8.0)
            watch.wait_for(
                lambda s: (
                    s.state == EpisodeStatus.ACTIVE and s.replans >= 2 and s.learner_available
                ),
                "the learner back on the next goal",
            )


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "hung_learner_check", HungLearnerCheck)
