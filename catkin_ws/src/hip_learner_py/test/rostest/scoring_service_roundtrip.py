#!/usr/bin/env python3
"""rostest: round trips of hip_msgs/ScoreTrajectories against the real node."""

import math
import unittest

import rospy
import rostest

from hip_msgs.srv import ScoreTrajectories, ScoreTrajectoriesRequest

SERVICE = "/hip_scoring/score_trajectories"


def request(k: int, h: int, values=None) -> ScoreTrajectoriesRequest:
    req = ScoreTrajectoriesRequest(num_trajectories=k, horizon=h)
    req.header.frame_id = "base_link"
    req.positions = values if values is not None else [0.1 * i for i in range(k * h * 2)]
    return req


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

    def test_missing_model_is_reported_and_node_keeps_serving(self):
        for _ in range(3):
            response = self.score(request(200, 10))
            self.assertFalse(response.success)
            self.assertIn("/nonexistent/hip_dim_rgbd.pt does not exist", response.message)
            self.assertAlmostEqual(response.eta, 64.0)


if __name__ == "__main__":
    rostest.rosrun("hip_learner_py", "scoring_service_roundtrip", ScoringServiceRoundTrip)
