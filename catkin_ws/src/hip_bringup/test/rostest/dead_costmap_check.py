#!/usr/bin/env python3
"""rostest: a costmap node that dies mid-run. The planner must keep driving on its last
grid, say the grid is stale in its status, and take the respawned node's grids again;
the goal is still reached. Run in lockstep and in real time (dead_costmap*.test)."""

import os
import signal
import time
import unittest

import rospy
import rostest
from stack_watch import StackWatch
from std_srvs.srv import SetBool

from hip_msgs.msg import EpisodeStatus


class DeadCostmapCheck(unittest.TestCase):
    def test_the_planner_notices_a_dead_costmap_and_takes_it_back(self):
        rospy.init_node("dead_costmap_check")
        watch = StackWatch(self, "/dead_costmap_check")
        watch.drive_with_the_learner(-8.0, 8.0)  # 16 m to the left of the start
        self.assertNotIn("stale", watch.statuses[-1].message)
        pid = watch.pid_of("/hip_costmap")
        self.assertIsNotNone(pid)
        killed = time.time()
        os.kill(pid, signal.SIGKILL)  # a crash: no shutdown, no last message
        stale = watch.wait_for(
            lambda s: "cost grid stale" in s.message, "the status to say the grid is stale", 60.0
        )
        self.assertEqual(stale.state, EpisodeStatus.ACTIVE, stale.message)
        self.assertGreater(
            len([t for t in watch.commands if t > killed]), 10, "cmd_vel stopped with the costmap"
        )
        # roslaunch starts it again (costmap.launch respawn, after respawn_delay of wall
        # time): the simulator is paused meanwhile, or in lockstep (which runs many times
        # faster than real time) the robot would be at the goal before it is back.
        pause = rospy.ServiceProxy("/husky_sim/pause", SetBool)
        pause(True)
        try:
            deadline = time.time() + 60.0
            while watch.pid_of("/hip_costmap") in (None, pid) and time.time() < deadline:
                time.sleep(0.2)
            self.assertNotIn(watch.pid_of("/hip_costmap"), (None, pid), "no respawn")
            time.sleep(1.0)  # its subscriptions
        finally:
            pause(False)
        replans = watch.statuses[-1].replans
        back = watch.wait_for(
            lambda s: (
                s.state != EpisodeStatus.ACTIVE
                or (s.replans > replans and "stale" not in s.message)
            ),
            "a replan with the respawned node's grid",
            60.0,
        )
        self.assertEqual(back.state, EpisodeStatus.ACTIVE, f"ended on a stale grid: {back}")
        done = watch.wait_for(lambda s: s.state != EpisodeStatus.ACTIVE, "the end", 240.0)
        self.assertEqual(done.state, EpisodeStatus.SUCCEEDED, done.message)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "dead_costmap_check", DeadCostmapCheck)
