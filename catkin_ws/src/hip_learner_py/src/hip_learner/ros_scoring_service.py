"""rospy glue of the scoring service: converts hip_msgs/ScoreTrajectories to and from
the ROS-free checks in :mod:`hip_learner.scoring`.

Every failure is an error response naming the problem; the node keeps serving.
"""

from __future__ import annotations

import numpy as np
import rospy

from hip_learner.scoring import ScoringError, check_model_file, trajectories_from_request
from hip_msgs.srv import ScoreTrajectories, ScoreTrajectoriesResponse

# Paper Table I: the sigma-induced upper bound of log q.
DEFAULT_ETA = 64.0


class ScoringServiceNode:
    def __init__(self) -> None:
        self.model_path = rospy.get_param("~model_path")
        self.eta = float(rospy.get_param("~eta", DEFAULT_ETA))
        self.model = None
        self.model_error = ""
        self._load_model()
        self.service = rospy.Service("~score_trajectories", ScoreTrajectories, self.handle)
        rospy.loginfo("scoring service ready at %s", self.service.resolved_name)

    def _load_model(self) -> None:
        """Tries to load the model; on failure remembers and logs why."""
        try:
            check_model_file(self.model_path)
            # Loading the TorchScript DIM arrives with the learner (issue 5).
            raise ScoringError(f"{self.model_path}: loading TorchScript models is not built yet")
        except ScoringError as error:
            self.model_error = f"no model loaded: {error}"
            rospy.logerr(self.model_error)

    def _score(self, trajectories: np.ndarray) -> np.ndarray:
        if self.model is None:
            self._load_model()  # the file may have appeared since the last request
        if self.model is None:
            raise ScoringError(self.model_error)
        raise ScoringError("scoring is not built yet")

    def handle(self, request) -> ScoreTrajectoriesResponse:
        response = ScoreTrajectoriesResponse(eta=self.eta)
        try:
            trajectories = trajectories_from_request(
                request.positions, request.num_trajectories, request.horizon
            )
            response.log_likelihoods = self._score(trajectories).tolist()
            response.success = True
        except ScoringError as error:
            response.success = False
            response.message = str(error)
            rospy.logwarn_throttle(5.0, "scoring request refused: %s", error)
        return response


def main() -> None:
    rospy.init_node("hip_scoring_service")
    ScoringServiceNode()
    rospy.spin()
