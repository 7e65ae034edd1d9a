#!/usr/bin/env python3
"""rostest: round trips of hip_msgs/ScoreTrajectories and PredictControl against the real nodes."""

import math
import unittest

import numpy as np
import rospy
import rostest
import torch
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image

from hip_learner.export import save_model
from hip_learner.model import BehaviourCloning, ImitativeModel, ModelConfig
from hip_msgs.srv import (
    PredictControl,
    PredictControlRequest,
    ScoreTrajectories,
    ScoreTrajectoriesRequest,
)

SERVICE = "/hip_scoring/score_trajectories"
REAL = "/hip_scoring_real/score_trajectories"
MODEL = "/tmp/hip_rostest_scoring_dim.pt"
CONTROL = "/hip_control_real/predict_control"
BC_MODEL = "/tmp/hip_rostest_control_bc.pt"
META = {"H": 10, "H_past": 10, "sigma": 0.01, "eta": 64.0, "depth_max": 30.0}


def request(k: int, h: int, values=None) -> ScoreTrajectoriesRequest:
    req = ScoreTrajectoriesRequest(num_trajectories=k, horizon=h)
    req.header.frame_id = "base_link"
    req.positions = values if values is not None else [0.1 * i for i in range(k * h * 2)]
    return req


_PUBLISHERS: dict = {}


def _publisher(topic: str, kind):
    if topic not in _PUBLISHERS:
        _PUBLISHERS[topic] = rospy.Publisher(topic, kind, queue_size=10, latch=True)
    return _PUBLISHERS[topic]


def publish_observation(
    ns: str, depth_late: float = 0.0, at: float = 100.0, encoding: str = "rgb8"
) -> rospy.Time:
    """A camera frame and an odometry pose on the topics under ns (latched); their stamp.
    With depth_late the depth image is stamped that many seconds after the RGB one; the
    colour image claims `encoding` (another than rgb8: a frame the service must refuse)."""
    rgb_pub = _publisher(f"{ns}/rgb", Image)
    depth_pub = _publisher(f"{ns}/depth", Image)
    odom_pub = _publisher(f"{ns}/odom", Odometry)
    stamp = rospy.Time(at)
    rgb = Image(
        height=100,
        width=100,
        encoding=encoding,
        step=300,
        data=np.random.default_rng(0).integers(0, 255, 30000, dtype=np.uint8).tobytes(),
    )
    depth = Image(
        height=100,
        width=100,
        encoding="32FC1",
        step=400,
        data=np.full(10000, 5.0, dtype=np.float32).tobytes(),
    )
    rgb.header.stamp = stamp
    depth.header.stamp = stamp + rospy.Duration(depth_late)
    odom = Odometry()
    odom.header.stamp = stamp
    odom.pose.pose.orientation.w = 1.0
    rgb_pub.publish(rgb)
    depth_pub.publish(depth)
    odom_pub.publish(odom)
    return stamp


class ScoringServiceRoundTrip(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("scoring_service_roundtrip")
        rospy.wait_for_service(SERVICE, timeout=30.0)
        cls.score = rospy.ServiceProxy(SERVICE, ScoreTrajectories)

    def test_wrong_shape_is_refused_by_name(self):
        response = self.score(request(200, 10, [0.0] * 7))
        self.assertFalse(response.success)
        self.assertIn("expected K*H*2 = 4000", response.message)
        self.assertEqual(len(response.log_likelihoods), 0)

    def test_nan_is_refused(self):
        values = [0.0] * (3 * 10 * 2)
        values[25] = math.nan
        response = self.score(request(3, 10, values))
        self.assertFalse(response.success)
        self.assertIn("NaN", response.message)
        self.assertIn("index 1", response.message)

    def test_real_model_scores_k_trajectories(self):
        torch.manual_seed(0)
        save_model(
            ImitativeModel(ModelConfig()),
            MODEL,
            {"kind": "dim", "modality": "rgbd", **META},
        )
        rospy.wait_for_service(REAL, timeout=30.0)
        score = rospy.ServiceProxy(REAL, ScoreTrajectories)
        # Before any observation: refused, and the reason says what is missing.
        response = score(request(200, 10))
        self.assertFalse(response.success)
        self.assertIn("no camera image", response.message)
        # An RGB and a depth image 0.5 s apart are not one frame: still refused.
        publish_observation("/test", depth_late=0.5)
        rospy.sleep(1.0)
        response = score(request(200, 10))
        self.assertFalse(response.success)
        self.assertIn("no camera image", response.message)
        stamp = publish_observation("/test")
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        while rospy.Time.now() < deadline:
            response = score(request(200, 10))
            if response.success:
                break
            rospy.sleep(0.2)
        self.assertTrue(response.success, response.message)
        self.assertEqual(len(response.log_likelihoods), 200)
        self.assertTrue(all(math.isfinite(v) and v <= 64.0 for v in response.log_likelihoods))
        self.assertIn("hip_rostest_scoring_dim.pt@", response.model_id)
        self.assertEqual(response.observation_stamp, stamp)
        # No familiarity statistics beside this model: the service says so with NaN.
        self.assertTrue(math.isnan(response.unfamiliarity))
        # The image's age at the planning step asked for.
        late = request(200, 10)
        late.header.stamp = stamp + rospy.Duration(0.3)
        self.assertAlmostEqual(score(late).image_age, 0.3, places=5)
        # A frame the model cannot read (an encoding it does not take) is refused as it
        # comes: the answers go on with the last good frame and say so, and its age.
        publish_observation("/test", at=100.5, encoding="mono8")
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        late.header.stamp = rospy.Time(100.5)
        while rospy.Time.now() < deadline:
            response = score(late)
            if "refused" in response.message:
                break
            rospy.sleep(0.2)
        self.assertTrue(response.success, response.message)
        self.assertIn("1 frames refused since, the last: colour image encoding is mono8",
                      response.message)  # fmt: skip
        self.assertEqual(response.observation_stamp, stamp)
        self.assertAlmostEqual(response.image_age, 0.5, places=5)
        publish_observation("/test", at=102.0)  # a good frame again: nothing to say
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        while rospy.Time.now() < deadline and score(late).message:
            rospy.sleep(0.2)
        self.assertEqual(score(late).message, "")
        # A malformed request is refused and the node stays up.
        self.assertFalse(score(request(5, 10, [math.nan] * 100)).success)
        self.assertTrue(score(request(3, 10)).success)

    def test_bc_control_for_a_goal(self):
        torch.manual_seed(0)
        actions = [[v, w] for v in (0.25, 0.5, 0.75, 1.0) for w in (-1.5, -0.75, 0.0, 0.75, 1.5)]
        save_model(
            BehaviourCloning(ModelConfig(), len(actions)),
            BC_MODEL,
            {"kind": "bc", "modality": "rgbd", "actions": actions, **META},
        )
        rospy.wait_for_service(CONTROL, timeout=30.0)
        control = rospy.ServiceProxy(CONTROL, PredictControl)
        publish_observation("/test_bc")
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        while rospy.Time.now() < deadline:
            response = control(PredictControlRequest(goal_x=12.0, goal_y=-3.0))
            if response.success:
                break
            rospy.sleep(0.2)
        self.assertTrue(response.success, response.message)
        self.assertIn([response.linear, response.angular], actions)
        self.assertEqual(actions[response.action_index], [response.linear, response.angular])
        self.assertTrue(0.0 < response.probability <= 1.0)
        self.assertIn("hip_rostest_control_bc.pt@", response.model_id)
        # A NaN goal is refused by name and the node keeps serving.
        refused = control(PredictControlRequest(goal_x=math.nan, goal_y=0.0))
        self.assertFalse(refused.success)
        self.assertIn("goal must be two finite numbers", refused.message)
        self.assertTrue(control(PredictControlRequest(goal_x=1.0, goal_y=0.0)).success)

    def test_missing_model_is_reported_and_node_keeps_serving(self):
        for _ in range(3):
            response = self.score(request(200, 10))
            self.assertFalse(response.success)
            self.assertIn("/nonexistent/hip_dim_rgbd.pt does not exist", response.message)
            self.assertAlmostEqual(response.eta, 64.0)


if __name__ == "__main__":
    rostest.rosrun("hip_learner_py", "scoring_service_roundtrip", ScoringServiceRoundTrip)
