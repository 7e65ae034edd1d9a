"""rospy glue of the learner's two services, both over camera and odometry:

* the scoring service (hip_msgs/ScoreTrajectories), answered with the imitative model;
* the control service (hip_msgs/PredictControl) of the Behaviour Cloning baseline.

The model at work is :class:`hip_learner.inference.LoadedModel`, the checks and
the pose history are in :mod:`hip_learner.scoring`: all ROS-free. Every failure is an error response
naming the problem; the node keeps serving. Both publish /diagnostics every wall second
(diagnostic_updater): the model, the camera frames (their age, those refused), the requests
(answered, refused, the last latency).
"""

from __future__ import annotations

import math
import threading
import time

import diagnostic_updater
import message_filters
import numpy as np
import rospy
import torch
from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image

from hip_learner.export import ETA, ModelLoadError
from hip_learner.inference import LoadedModel
from hip_learner.scoring import PoseHistory, ScoringError, image_arrays, trajectories_from_request
from hip_msgs.srv import (
    PredictControl,
    PredictControlResponse,
    ScoreTrajectories,
    ScoreTrajectoriesResponse,
)


def yaw_of(q) -> float:
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


class LearnerNode:
    """A TorchScript model of `kind` and the latest observation: image and past positions."""

    kind = ""

    def __init__(self) -> None:
        self.model_path = rospy.get_param("~model_path")
        self.max_age = float(rospy.get_param("~max_observation_age", 1.0))
        torch.set_num_threads(int(rospy.get_param("~threads", 1)))
        self.model = None
        self.meta: dict = {}
        self.model_error = ""
        self.id = ""
        self.history = PoseHistory()
        self.frame = None  # the latest good frame: (rgb, depth, stamp), decoded
        self.refused_frames = 0  # frames refused since the last good one
        self.last_refusal = ""
        self._load_model()
        # tcp_nodelay: the latest frame and pose, not what Nagle's algorithm lets through.
        # An RGB frame goes with the depth frame stamped within ~pair_slop of it (the
        # simulator stamps both alike; a RealSense's aligned depth comes within a frame).
        cameras = [
            message_filters.Subscriber(topic, Image, queue_size=2, tcp_nodelay=True)
            for topic in ("camera/rgb/image_raw", "camera/depth/image_raw")
        ]
        self._pairs = message_filters.ApproximateTimeSynchronizer(
            cameras, queue_size=5, slop=float(rospy.get_param("~pair_slop", 0.05))
        )
        self._pairs.registerCallback(self._on_frame)
        rospy.Subscriber("odom", Odometry, self._on_odom, queue_size=10, tcp_nodelay=True)
        self.requests = {"answered": 0, "refused": 0, "last_ms": math.nan, "last_refusal": ""}
        self.diagnostics = diagnostic_updater.Updater()
        self.diagnostics.setHardwareID(rospy.get_name())
        self.diagnostics.add("model", self._diagnose_model)
        self.diagnostics.add("camera", self._diagnose_camera)
        self.diagnostics.add("requests", self._diagnose_requests)
        # Wall time: in lockstep the ROS clock may stand still while the stack waits.
        threading.Thread(target=self._report, daemon=True).start()

    def _report(self) -> None:
        while not rospy.is_shutdown():
            time.sleep(1.0)
            self.diagnostics.force_update()

    def _diagnose_model(self, d):
        if self.model is None:
            d.summary(DiagnosticStatus.ERROR, self.model_error or "no model")
        else:
            d.summary(DiagnosticStatus.OK, self.id)
            d.add("familiarity", self.model.familiarity_note)
        d.add("path", self.model_path)
        return d

    def _diagnose_camera(self, d):
        frame = self.frame
        if frame is None:
            d.summary(DiagnosticStatus.WARN, "no camera frame yet")
        elif self.refused_frames:
            d.summary(
                DiagnosticStatus.WARN, f"{self.refused_frames} frames refused: {self.last_refusal}"
            )
        else:
            d.summary(DiagnosticStatus.OK, "frames coming")
        if frame is not None and self.history.latest is not None:
            d.add(
                "frame age behind odometry (s)", f"{self.history.latest[0] - frame[2].to_sec():.3f}"
            )
        d.add("frames refused since the last good one", str(self.refused_frames))
        return d

    def _diagnose_requests(self, d):
        r = self.requests
        level = DiagnosticStatus.WARN if r["last_refusal"] else DiagnosticStatus.OK
        d.summary(level, f"last refused: {r['last_refusal']}" if r["last_refusal"] else "answering")
        for key in ("answered", "refused"):
            d.add(key, str(r[key]))
        d.add("last request (ms)", f"{r['last_ms']:.1f}")
        return d

    def count(self, started: float, refusal: str = "") -> None:
        """A request answered (refusal empty) or refused, and how long it took."""
        self.requests["refused" if refusal else "answered"] += 1
        self.requests["last_refusal"] = refusal
        self.requests["last_ms"] = 1000.0 * (time.perf_counter() - started)

    def _load_model(self) -> None:
        try:
            self.model = LoadedModel(self.model_path, self.kind)
            self.model.warm_up()  # before the first request, not during it
            self.meta, self.id = self.model.meta, self.model.id
            rospy.loginfo("%s model: %s (%s)", self.kind, self.id, self.model.familiarity_note)
        except ModelLoadError as error:
            self.model = None
            self.model_error = f"no model loaded: {error}"
            rospy.logerr(self.model_error)

    def _on_frame(self, rgb: Image, depth: Image) -> None:
        # Decoded as it comes: a frame the model cannot read (wrong encoding, too few
        # bytes, no pixels) is refused here, said in the log (once per reason a few
        # seconds) and in every answer until a good frame replaces it; requests go on
        # with the last good frame, whose age each answer gives.
        try:
            arrays = image_arrays(rgb, depth)
        except ScoringError as error:
            self.refused_frames += 1
            self.last_refusal = str(error)
            rospy.logwarn_throttle_identical(5.0, f"camera frame refused: {error}")
            return
        self.frame = (*arrays, rgb.header.stamp)  # one assignment: a request sees a whole pair
        self.refused_frames, self.last_refusal = 0, ""

    def _on_odom(self, msg: Odometry) -> None:
        p = msg.pose.pose
        self.history.add(
            msg.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation)
        )

    def observation(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, rospy.Time]:
        """The latest frame (rgb, depth), the past positions and the frame's stamp."""
        if self.model is None:
            self._load_model()  # the file may have appeared since the last request
        if self.model is None:
            raise ScoringError(self.model_error)
        frame = self.frame
        if frame is None:
            why = (
                f"; {self.refused_frames} frames refused, the last: {self.last_refusal}"
                if self.refused_frames
                else ""
            )
            raise ScoringError(
                "no camera image received yet: no camera/rgb and camera/depth images stamped "
                f"within ~pair_slop of each other{why}"
            )
        rgb, depth, stamp = frame
        past = self.history.past(self.model.config.past)
        age = self.history.latest[0] - stamp.to_sec()
        if age > self.max_age:
            raise ScoringError(
                f"stale observation: the camera image is {age:.2f} s older than odometry"
            )
        return rgb, depth, past, stamp

    def note(self) -> str:
        """What an answer says beside its scores: frames refused since the last good one."""
        if not self.refused_frames:
            return ""
        return (
            f"scored on the last good frame; {self.refused_frames} frames refused since, "
            f"the last: {self.last_refusal}"
        )


class ScoringServiceNode(LearnerNode):
    """~score_trajectories: K trajectories in, K log-likelihoods (clamped at eta) out."""

    kind = "dim"

    def __init__(self) -> None:
        super().__init__()
        self.eta = float(rospy.get_param("~eta", ETA))
        self.service = rospy.Service("~score_trajectories", ScoreTrajectories, self.handle)
        rospy.loginfo("scoring service ready at %s", self.service.resolved_name)

    def handle(self, request) -> ScoreTrajectoriesResponse:
        response = ScoreTrajectoriesResponse(eta=self.eta, image_age=float("nan"))
        started = time.perf_counter()
        try:
            horizon = self.meta.get("H") if self.model is not None else None
            trajectories = trajectories_from_request(
                request.positions, request.num_trajectories, request.horizon, horizon
            )
            rgb, depth, past, stamp = self.observation()
            response.log_likelihoods = self.model.score(
                rgb, depth, past, trajectories, self.eta
            ).tolist()
            response.model_id = self.id
            response.observation_stamp = stamp
            # The image's age at the planning step it is asked for (its pose's stamp).
            response.image_age = (request.header.stamp - stamp).to_sec()
            response.unfamiliarity = self.model.unfamiliarity(rgb, depth)  # NaN: no statistics
            response.message = self.note()
            response.success = True
        except ScoringError as error:
            response.success = False
            response.unfamiliarity = float("nan")
            response.message = str(error)
            rospy.logwarn_throttle(5.0, "scoring request refused: %s", error)
        self.count(started, "" if response.success else response.message)
        return response


class ControlServiceNode(LearnerNode):
    """~predict_control: a goal in the robot frame in, the BC model's (v, w) out."""

    kind = "bc"

    def __init__(self) -> None:
        super().__init__()
        self.goal_distance = float(rospy.get_param("~goal_distance", 2.0))
        self.service = rospy.Service("~predict_control", PredictControl, self.handle)
        rospy.loginfo("control service ready at %s", self.service.resolved_name)

    def handle(self, request) -> PredictControlResponse:
        response = PredictControlResponse()
        started = time.perf_counter()
        try:
            goal = (request.goal_x, request.goal_y)
            if not all(map(math.isfinite, goal)):
                raise ScoringError(f"goal must be two finite numbers, got {list(goal)}")
            rgb, depth, past, stamp = self.observation()
            index, probability, (v, w) = self.model.control(
                rgb, depth, past, goal, self.goal_distance
            )
            response.linear, response.angular = v, w
            response.action_index, response.probability = index, probability
            response.model_id = self.id
            response.observation_stamp = stamp
            response.message = self.note()
            response.success = True
        except ScoringError as error:
            response.success = False
            response.message = str(error)
            rospy.logwarn_throttle(5.0, "control request refused: %s", error)
        self.count(started, "" if response.success else response.message)
        return response


def main_scoring() -> None:
    rospy.init_node("hip_scoring_service")
    ScoringServiceNode()
    rospy.spin()


def main_control() -> None:
    rospy.init_node("hip_control_service")
    ControlServiceNode()
    rospy.spin()
