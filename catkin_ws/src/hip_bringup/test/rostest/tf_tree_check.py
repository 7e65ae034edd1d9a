#!/usr/bin/env python3
"""rostest: the tf tree of the simulated Husky, its sensor frames from the URDF."""

import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
import yaml
from sensor_msgs.msg import Image, PointCloud2

# What each frame hangs from and who publishes it.
EXPECTED = {
    "odom": ("map", "/husky_sim"),
    "base_link": ("odom", "/husky_sim"),
    "base_footprint": ("base_link", "/robot_state_publisher"),
    "camera_link": ("base_link", "/robot_state_publisher"),
    "camera_optical": ("camera_link", "/robot_state_publisher"),
    "lidar": ("base_link", "/robot_state_publisher"),
    "front_left_wheel_link": ("base_link", "/robot_state_publisher"),
    "rear_right_wheel_link": ("base_link", "/robot_state_publisher"),
}


class TfTreeCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("tf_tree_check")
        cls.buffer = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.buffer)

    def frames(self) -> dict:
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        while not rospy.is_shutdown():
            frames = yaml.safe_load(self.buffer.all_frames_as_yaml()) or {}
            if set(EXPECTED) <= set(frames) or rospy.Time.now() > deadline:
                return frames
            rospy.sleep(0.2)
        return {}

    def test_every_frame_hangs_where_it_should_and_is_published_once(self):
        self.assertTrue(rospy.has_param("/robot_description"))
        frames = self.frames()
        for child, (parent, broadcaster) in EXPECTED.items():
            self.assertIn(child, frames, f"{child} is not in the tf tree")
            self.assertEqual(frames[child]["parent"], parent, child)
            # the simulator does not publish the sensor frames beside the URDF
            self.assertEqual(frames[child]["broadcaster"], broadcaster, child)

    def test_the_sensors_messages_name_frames_of_the_tree(self):
        self.frames()
        for topic, kind in (("/camera/rgb/image_raw", Image), ("/lidar/points", PointCloud2)):
            msg = rospy.wait_for_message(topic, kind, timeout=20.0)
            t = self.buffer.lookup_transform(
                "map", msg.header.frame_id, rospy.Time(0), rospy.Duration(5.0)
            )
            self.assertIsNotNone(t, topic)

    def test_the_camera_looks_ahead_and_down_from_its_mount(self):
        self.frames()
        t = self.buffer.lookup_transform(
            "base_link", "camera_optical", rospy.Time(0), rospy.Duration(5.0)
        ).transform
        self.assertAlmostEqual(t.translation.x, 0.3, places=4)
        self.assertAlmostEqual(t.translation.z, 0.55, places=4)
        q = t.rotation
        x, y, z, w = q.x, q.y, q.z, q.w
        # the optical z axis (the view) in base_link: the third column of R
        view = np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
        self.assertGreater(view[0], 0.98)  # ahead
        self.assertAlmostEqual(view[2], -np.sin(np.radians(10.0)), places=4)  # 10 deg down


if __name__ == "__main__":
    rostest.rosrun("hip_bringup", "tf_tree_check", TfTreeCheck)
