"""What the stack rostests share: the planner's status and cmd_vel as they come, goals
as rviz sends them, and waiting for a status with a wall-clock limit."""

import time
import xmlrpc.client

import rosgraph
import rosnode
import rospy
from geometry_msgs.msg import PoseStamped, Twist

from hip_msgs.msg import EpisodeStatus

# the planner waits for it before it drives with the learner (learner.launch)
SCORING_SERVICE = "/hip_scoring/score_trajectories"


def phi_of(status: EpisodeStatus, planner: str = "/hip_planner") -> float:
    """The phi the planner's parameters give this status's unfamiliarity: its phi, or
    with adaptive_phi the ramp from phi to phi_unfamiliar (HybridPlannerParams::phiFor)."""
    p = {
        k: rospy.get_param(f"{planner}/{k}")
        for k in (
            "phi",
            "adaptive_phi",
            "phi_unfamiliar",
            "unfamiliarity_low",
            "unfamiliarity_high",
        )
    }
    u = status.unfamiliarity
    if not p["adaptive_phi"] or u != u:  # NaN: not measured
        return p["phi"]
    t = (u - p["unfamiliarity_low"]) / (p["unfamiliarity_high"] - p["unfamiliarity_low"])
    return p["phi"] + min(max(t, 0.0), 1.0) * (p["phi_unfamiliar"] - p["phi"])


class StackWatch:
    def __init__(self, test, caller: str):
        self.test = test  # the unittest.TestCase whose fail() a timeout calls
        self.caller = caller
        self.statuses: list[EpisodeStatus] = []
        self.commands: list[float] = []  # wall time of each cmd_vel
        rospy.Subscriber("/hip_planner/status", EpisodeStatus, self.statuses.append)
        rospy.Subscriber("/cmd_vel", Twist, lambda m: self.commands.append(time.time()))
        self._goal = rospy.Publisher(
            "/move_base_simple/goal", PoseStamped, queue_size=1, latch=True
        )

    def send_goal(self, x: float, y: float) -> None:
        """rviz's 2D Nav Goal: a PoseStamped in the map frame."""
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.header.stamp = rospy.Time(0)
        goal.pose.position.x, goal.pose.position.y = x, y
        goal.pose.orientation.w = 1.0
        self._goal.publish(goal)

    def drive_with_the_learner(self, x: float, y: float) -> EpisodeStatus:
        """Sends the goal (x, y) once the scoring service is up and waits for three
        replans that had the learner. (A goal sent while the model still loads, which on
        a loaded machine took over 4 s, left the robot standing until "stuck".)"""
        rospy.wait_for_service(SCORING_SERVICE, timeout=120.0)
        rospy.sleep(1.0)  # the goal publisher's subscribers, the planner's service proxy
        self.send_goal(x, y)
        return self.wait_for(
            lambda s: s.state == EpisodeStatus.ACTIVE and s.replans >= 3 and s.learner_available,
            "three hybrid replans",
        )

    def wait_for_commands(self, wall: float) -> None:
        """Until the planner sends cmd_vel (it has odometry, tf is flowing)."""
        deadline = time.time() + wall
        while not self.commands and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.05)
        if not self.commands:
            self.test.fail(f"no cmd_vel from the planner in {wall} s")
        time.sleep(0.5)  # a few more frames: the planner's tf buffer fills as the test's

    def wait_for(self, predicate, what: str, wall: float = 120.0) -> EpisodeStatus:
        """The first latest status that satisfies `predicate` within `wall` seconds."""
        deadline = time.time() + wall
        while time.time() < deadline and not rospy.is_shutdown():
            if self.statuses and predicate(self.statuses[-1]):
                return self.statuses[-1]
            time.sleep(0.05)
        last = self.statuses[-1] if self.statuses else None
        self.test.fail(f"timed out waiting for {what}; last status: {last}")

    def pid_of(self, node: str) -> int | None:
        """The node's process id from its XML-RPC API; None while it is not registered."""
        try:
            uri = rosnode.get_api_uri(rosgraph.Master(self.caller), node, skip_cache=True)
            if uri is None:
                return None
            code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(self.caller)
        except (OSError, xmlrpc.client.Error):
            return None
        return pid if code == 1 else None
