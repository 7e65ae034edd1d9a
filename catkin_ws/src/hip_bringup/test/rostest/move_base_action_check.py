#!/usr/bin/env python3
"""rostest: hip_planner serves move_base_msgs/MoveBaseAction as move_base does: a refused
goal is ABORTED with its reason and leaves the current one; cancel PREEMPTS and stops the
robot; a newer goal (action or topic) PREEMPTS the one before; an unreachable goal is
ABORTED with the failure's name; a goal in the map frame is reached (SUCCEEDED) with
feedback on the way, and then the simulator judges the robot no more (no stuck or
trapped while it stands at the goal)."""

import math
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from stack_watch import StackWatch

from hip_msgs.msg import CollisionEvent, EpisodeStatus


def goal(x: float, y: float, frame: str = "map") -> MoveBaseGoal:
    g = MoveBaseGoal()
    g.target_pose.header.frame_id = frame
    g.target_pose.pose.position.x, g.target_pose.pose.position.y = x, y
    g.target_pose.pose.orientation.w = 1.0
    return g


class MoveBaseActionCheck(unittest.TestCase):
    def test_the_action_interface(self):
        rospy.init_node("move_base_action_check")
        watch = StackWatch(self, "/move_base_action_check")
        feedback, events = [], []
        rospy.Subscriber("/husky_sim/collision_events", CollisionEvent, events.append)
        client = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
        other = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60.0)), "no /move_base server")
        self.assertTrue(other.wait_for_server(rospy.Duration(60.0)))
        # The simulator running (tf map -> odom, cmd_vel from the planner): a goal in the
        # map frame before tf has it would be refused, rightly.
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        self.assertTrue(buffer.can_transform("odom", "map", rospy.Time(0), rospy.Duration(60.0)))
        watch.wait_for_commands(60.0)

        def wait(c, limit=60.0):
            self.assertTrue(c.wait_for_result(rospy.Duration(limit)), "no result in time")
            return c.get_state(), c.get_goal_status_text()

        # A frame tf does not know: ABORTED, the reason in the result and the status.
        client.send_goal(goal(3.0, -8.0, frame="nowhere"))
        state, text = wait(client)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("goal refused: no transform from nowhere", text)
        refused = watch.wait_for(lambda s: s.goal_refused, "the refusal in the status")
        self.assertEqual(refused.state, EpisodeStatus.IDLE)

        # Driving, then cancelled: PREEMPTED, the status IDLE and the robot stopped.
        client.send_goal(goal(3.0, -8.0), feedback_cb=feedback.append)
        watch.wait_for(lambda s: s.state == EpisodeStatus.ACTIVE and s.replans >= 2, "driving")
        client.cancel_goal()
        state, _ = wait(client)
        self.assertEqual(state, GoalStatus.PREEMPTED)
        idle = watch.wait_for(lambda s: s.state == EpisodeStatus.IDLE, "the cancelled status")
        self.assertIn("cancelled", idle.message)
        self.assertTrue(feedback, "no feedback while driving")
        self.assertEqual(feedback[-1].base_position.header.frame_id, "odom")

        # A newer action goal preempts the one before it.
        other.send_goal(goal(3.0, -8.0))
        watch.wait_for(lambda s: s.state == EpisodeStatus.ACTIVE, "the first goal")
        client.send_goal(goal(3.0, -7.0))
        state, _ = wait(other)
        self.assertEqual(state, GoalStatus.PREEMPTED)
        # A goal that is not finite, on the topic, is refused: the action goal goes on.
        watch.statuses.clear()
        watch.send_goal(float("nan"), -8.0)
        refused = watch.wait_for(lambda s: "not finite" in s.goal_refused, "the NaN refusal")
        self.assertEqual(refused.state, EpisodeStatus.ACTIVE)
        self.assertTrue(math.isfinite(refused.goal.x) and math.isfinite(refused.goal.y))
        self.assertEqual(client.get_state(), GoalStatus.ACTIVE)

        # The action goal, reached: SUCCEEDED, with feedback that followed the robot.
        feedback.clear()
        client.send_goal(goal(3.0, -8.0), feedback_cb=feedback.append)
        state, text = wait(client, 150.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertEqual(text, "goal reached")
        # It followed the robot to the goal: (3, -8) in the map is (11, 0) in odom, which
        # starts at the start. (How far it was from it when the goal came depends on how
        # far the goals before it drove it.)
        xs = [f.base_position.pose.position.x for f in feedback]
        self.assertGreater(len(xs), 10)
        self.assertGreater(xs[-1] - xs[0], 1.0)
        self.assertLess(abs(xs[-1] - 11.0), 1.6)
        # Standing at the goal for 12 s of simulated time: an ended episode is not judged
        # (the simulator used to report stuck and trapped here).
        reached = rospy.get_time()
        while rospy.get_time() < reached + 12.0 and not rospy.is_shutdown():
            rospy.sleep(0.5)
        judged = [e.type for e in events if e.header.stamp.to_sec() > reached + 0.5]
        self.assertNotIn(CollisionEvent.STUCK, judged)
        self.assertNotIn(CollisionEvent.TRAPPED, judged)

        # An unreachable goal (outside the geofence): ABORTED with the failure's name.
        client.send_goal(goal(30.0, -8.0))
        state, text = wait(client)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertTrue(text.startswith("unreachable: "), text)

        # A topic goal preempts an action goal.
        client.send_goal(goal(-8.0, 3.0))
        watch.wait_for(lambda s: s.state == EpisodeStatus.ACTIVE, "an action goal")
        watch.send_goal(3.0, -8.0)
        state, text = wait(client)
        self.assertEqual(state, GoalStatus.PREEMPTED)
        self.assertIn("goal topic", text)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "move_base_action_check", MoveBaseActionCheck)
