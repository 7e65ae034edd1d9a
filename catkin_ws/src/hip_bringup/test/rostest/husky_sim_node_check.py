#!/usr/bin/env python3
"""rostest: husky_sim_node drives on /cmd_vel, resets, and publishes what it should."""

import math
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from visualization_msgs.msg import MarkerArray

from hip_msgs.msg import CollisionEvent
from hip_msgs.srv import ResetEpisode, ResetEpisodeRequest


class HuskySimNodeCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("husky_sim_node_check")
        rospy.wait_for_service("/husky_sim/reset", timeout=30.0)
        cls.reset = rospy.ServiceProxy("/husky_sim/reset", ResetEpisode)
        cls.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)

    def test_cmd_vel_moves_the_robot(self):
        start = rospy.wait_for_message("/ground_truth/odom", Odometry, timeout=10.0)
        twist = Twist()
        twist.linear.x = 0.8
        rate = rospy.Rate(20)
        for _ in range(50):  # 2.5 s
            self.cmd.publish(twist)
            rate.sleep()
        end = rospy.wait_for_message("/ground_truth/odom", Odometry, timeout=5.0)
        moved = end.pose.pose.position.x - start.pose.pose.position.x
        self.assertGreater(moved, 1.0)
        self.assertLess(abs(end.pose.pose.position.y - start.pose.pose.position.y), 0.1)
        odom = rospy.wait_for_message("/odom", Odometry, timeout=5.0)
        self.assertEqual(odom.header.frame_id, "odom")
        self.assertEqual(odom.child_frame_id, "base_link")

    def test_each_goal_restarts_the_collision_heuristics(self):
        # Standing still: "stuck" every 4 s of stillness. A goal 2 s after one restarts
        # the windows, so the next comes 4 s after the goal, not 4 s after the last one.
        events = []
        sub = rospy.Subscriber("/husky_sim/collision_events", CollisionEvent, events.append)
        goals = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=False)
        self.assertTrue(
            self.reset(ResetEpisodeRequest(seed=5, use_pose=True, x=-6.0, y=-6.0)).success
        )
        deadline = rospy.get_time() + 20.0
        while not any(e.type == CollisionEvent.STUCK for e in events):
            self.assertLess(rospy.get_time(), deadline, "no stuck event while standing still")
            rospy.sleep(0.05)
        last = max(e.header.stamp.to_sec() for e in events if e.type == CollisionEvent.STUCK)
        while goals.get_num_connections() == 0:
            rospy.sleep(0.05)
        while (
            rospy.wait_for_message("/odom", Odometry, timeout=5.0).header.stamp.to_sec() < last + 2
        ):
            pass
        goal_time = rospy.wait_for_message("/odom", Odometry, timeout=5.0).header.stamp.to_sec()
        goal = PoseStamped()
        goal.header.frame_id = "odom"
        goal.pose.position.x = 5.0
        goals.publish(goal)
        while not [e for e in events if e.header.stamp.to_sec() > goal_time]:
            self.assertLess(rospy.get_time(), deadline + 20.0, "no event after the goal")
            rospy.sleep(0.05)
        sub.unregister()
        first = min(
            (e for e in events if e.header.stamp.to_sec() > goal_time),
            key=lambda e: e.header.stamp.to_sec(),
        )
        self.assertEqual(first.type, CollisionEvent.STUCK)
        # (at 30 Hz the goal reaches the node within a few frames of goal_time)
        self.assertGreater(first.header.stamp.to_sec(), goal_time + 3.9)
        self.assertLess(first.header.stamp.to_sec(), goal_time + 4.6)

    def test_reset_to_a_pose_and_refusals(self):
        response = self.reset(ResetEpisodeRequest(seed=3, use_pose=True, x=-6.0, y=6.0, yaw=1.0))
        self.assertTrue(response.success, response.message)
        rospy.sleep(0.3)
        truth = rospy.wait_for_message("/ground_truth/odom", Odometry, timeout=5.0)
        self.assertAlmostEqual(truth.pose.pose.position.x, -6.0, delta=0.05)
        self.assertAlmostEqual(truth.pose.pose.position.y, 6.0, delta=0.05)
        outside = self.reset(ResetEpisodeRequest(seed=3, use_pose=True, x=50.0, y=0.0))
        self.assertFalse(outside.success)
        self.assertIn("outside the geofence", outside.message)
        in_bush = self.reset(ResetEpisodeRequest(seed=3, use_pose=True, x=4.0, y=0.0))
        self.assertFalse(in_bush.success)
        self.assertIn("inside an obstacle", in_bush.message)
        seeded = self.reset(ResetEpisodeRequest(seed=11))
        again = self.reset(ResetEpisodeRequest(seed=11))
        self.assertTrue(seeded.success)
        self.assertEqual((seeded.x, seeded.y, seeded.yaw), (again.x, again.y, again.yaw))

    def test_sensor_messages_are_well_formed(self):
        rgb = rospy.wait_for_message("/camera/rgb/image_raw", Image, timeout=10.0)
        self.assertEqual((rgb.width, rgb.height, rgb.encoding), (100, 100, "rgb8"))
        self.assertEqual(len(rgb.data), 100 * 100 * 3)
        depth = rospy.wait_for_message("/camera/depth/image_raw", Image, timeout=10.0)
        self.assertEqual(depth.encoding, "32FC1")
        info = rospy.wait_for_message("/camera/rgb/camera_info", CameraInfo, timeout=10.0)
        # 100 degrees horizontal field of view over 100 pixels.
        self.assertAlmostEqual(info.K[0], 50.0 / math.tan(math.radians(50.0)), places=3)
        cloud = rospy.wait_for_message("/lidar/points", PointCloud2, timeout=10.0)
        self.assertEqual(cloud.header.frame_id, "lidar")
        self.assertGreater(cloud.width, 1000)
        markers = rospy.wait_for_message("/husky_sim/world_markers", MarkerArray, timeout=10.0)
        namespaces = {m.ns for m in markers.markers}
        self.assertTrue({"terrain", "tree", "bush", "wall", "tall_grass"} <= namespaces)
        # The Oracle's map: rigid parts and the outside of the geofence occupied, the start free.
        grid = rospy.wait_for_message("/husky_sim/global_map", OccupancyGrid, timeout=10.0)
        self.assertEqual(grid.header.frame_id, "map")
        self.assertAlmostEqual(grid.info.resolution, 0.25, places=5)

        def at(x, y):
            i = int((x - grid.info.origin.position.x) / grid.info.resolution)
            j = int((y - grid.info.origin.position.y) / grid.info.resolution)
            return grid.data[j * grid.info.width + i]

        # The world's frame rate, which the planner's hold_frames count (tiny.yaml: 30 Hz).
        self.assertAlmostEqual(rospy.get_param("/husky_sim/frame_rate_hz"), 30.0)
        self.assertEqual(at(-8.0, -8.0), 0)
        self.assertEqual(grid.data[0], 100)  # the terrain's corner, outside the geofence
        occupied = sum(1 for v in grid.data if v == 100) / len(grid.data)
        self.assertTrue(0.0 < occupied < 0.6, occupied)


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "husky_sim_node_check", HuskySimNodeCheck)
