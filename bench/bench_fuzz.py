#!/usr/bin/env python3
"""make fuzz: the running stack against randomly malformed input (seeded).

Starts sim.launch (free running, HIP, the tiny world, a goal ahead) and sends
`--messages` (default 20,000) messages and service requests drawn from `--seed`:
PointCloud2 on lidar/points (wrong steps, lengths, field offsets and types,
absurd sizes, NaN/inf/huge points, unknown frames), Image on the camera topics
(unknown encodings, 0x0, short data, huge claimed sizes), PoseStamped goals (NaN,
inf, far, unknown frames, zero quaternions) on the goal topic and as move_base
action goals, Twist on cmd_vel (NaN, inf, huge), /clock jumps (back and forth,
beside the simulator's clock), and requests to the scoring service, the
simulator's reset and the costmap's reset. Then it checks every node still runs the
process it ran before (the costmap node respawns when it dies: a new pid counts as a
death) and still works: the costmap publishes a grid, the scoring service answers,
the planner publishes its status.

Writes bench/results/fuzz.json: messages_sent (per kind), node_deaths (target 0),
unreported_refusals (target 0: an action goal that never got a result, a service
request refused without a reason), and what the after-check saw.
"""

from __future__ import annotations

import argparse
import json
import struct
import sys
import time
from pathlib import Path

import numpy as np
from ros_nodes import node_pids
from timing import measured_at

ROOT = Path(__file__).resolve().parents[1]
NODES = ["/husky_sim", "/hip_costmap", "/hip_scoring", "/hip_planner"]
FRAMES = ["lidar", "base_link", "odom", "map", "", "nowhere", "camera_optical"]


def odd_float(rng) -> float:
    return float(rng.choice([np.nan, np.inf, -np.inf, 1e30, -1e30, 0.0, rng.normal(0, 5)]))


def fuzz_cloud(rng):
    from sensor_msgs.msg import PointCloud2, PointField

    msg = PointCloud2()
    msg.header.frame_id = str(rng.choice(FRAMES))
    n = int(rng.integers(0, 2000))
    fields = []
    for k, name in enumerate(["x", "y", "z", "ring"][: int(rng.integers(0, 5))]):
        offset = 4 * k if rng.random() < 0.8 else int(rng.integers(0, 1 << 16))
        datatype = PointField.FLOAT32 if rng.random() < 0.8 else int(rng.integers(0, 12))
        fields.append(PointField(name=name, offset=offset, datatype=datatype, count=1))
    msg.fields = fields
    msg.point_step = 16 if rng.random() < 0.7 else int(rng.integers(0, 64))
    points = rng.normal(0, 8, (n, 4)).astype(np.float32)
    if rng.random() < 0.3:
        points[rng.random(n) < 0.2] = np.float32(odd_float(rng))
    data = points.tobytes()
    if rng.random() < 0.3:
        data = data[: int(rng.integers(0, len(data) + 1))]
    msg.data = data
    msg.width = n if rng.random() < 0.7 else int(rng.integers(0, 1 << 32))
    msg.height = 1 if rng.random() < 0.8 else int(rng.integers(0, 1 << 16))
    # (uint32 like the field: an overflowing product wraps, as in a C++ driver)
    msg.row_step = (msg.width * msg.point_step) % (1 << 32)
    if rng.random() < 0.3:
        msg.row_step = int(rng.integers(0, 1 << 32))
    msg.is_bigendian = bool(rng.random() < 0.1)
    msg.is_dense = bool(rng.random() < 0.5)
    return msg


def fuzz_image(rng, depth: bool):
    from sensor_msgs.msg import Image

    msg = Image()
    msg.header.frame_id = str(rng.choice(FRAMES))
    encodings = ["32FC1", "16UC1"] if depth else ["rgb8", "bgr8", "rgba8"]
    msg.encoding = str(rng.choice(encodings + ["mono8", "", "8UC1", "yuv422", "rgb16"]))
    w, h = int(rng.integers(0, 160)), int(rng.integers(0, 160))
    if rng.random() < 0.1:
        w, h = int(rng.integers(0, 1 << 31)), int(rng.integers(0, 1 << 31))
    msg.width, msg.height = w, h
    msg.step = (w * 4) % (1 << 32) if rng.random() < 0.7 else int(rng.integers(0, 1 << 20))
    size = min(w * h * 4, 160 * 160 * 4)
    if rng.random() < 0.3:
        size = int(rng.integers(0, size + 1))
    msg.data = rng.integers(0, 256, size, dtype=np.uint8).tobytes()
    msg.is_bigendian = int(rng.random() < 0.1)
    return msg


def fuzz_goal(rng):
    from geometry_msgs.msg import PoseStamped

    msg = PoseStamped()
    msg.header.frame_id = str(rng.choice(FRAMES))
    msg.pose.position.x, msg.pose.position.y = odd_float(rng), odd_float(rng)
    q = msg.pose.orientation
    q.x, q.y, q.z, q.w = (odd_float(rng) if rng.random() < 0.3 else 0.0 for _ in range(4))
    return msg


def fuzz_action_goal(rng, index: int):
    """A move_base action goal with its own id (its result is looked for by the id)."""
    from move_base_msgs.msg import MoveBaseActionGoal

    msg = MoveBaseActionGoal()
    msg.goal_id.id = f"fuzz-{index}"
    msg.goal.target_pose = fuzz_goal(rng)
    return msg


def fuzz_clock(rng, now: float):
    """A /clock message: a jump back (even before zero: clamped to 0) or forward."""
    import rospy
    from rosgraph_msgs.msg import Clock

    jump = float(rng.choice([-1000.0, -10.0, -0.5, 0.5, 10.0, 1000.0]))
    return Clock(clock=rospy.Time.from_sec(max(0.0, now + jump)))


def fuzz_twist(rng):
    from geometry_msgs.msg import Twist

    msg = Twist()
    msg.linear.x, msg.angular.z = odd_float(rng), odd_float(rng)
    return msg


def fuzz_score_request(rng):
    from hip_msgs.srv import ScoreTrajectoriesRequest

    k, h = int(rng.integers(0, 300)), int(rng.choice([0, 1, 9, 10, 11, 1000]))
    n = k * h * 2 if rng.random() < 0.6 else int(rng.integers(0, 5000))
    positions = rng.normal(0, 2, min(n, 100_000)).astype(np.float32)
    if rng.random() < 0.3 and positions.size:
        positions[rng.integers(0, positions.size)] = np.float32(odd_float(rng))
    req = ScoreTrajectoriesRequest(num_trajectories=k, horizon=h, positions=positions.tolist())
    req.header.frame_id = str(rng.choice(FRAMES))
    return req


def fuzz_reset_request(rng):
    from hip_msgs.srv import ResetEpisodeRequest

    return ResetEpisodeRequest(
        seed=int(rng.integers(0, 1 << 63)),
        use_pose=bool(rng.random() < 0.7),
        x=odd_float(rng),
        y=odd_float(rng),
        yaw=odd_float(rng),
    )


def after_checks() -> dict:
    """The stack still works: a grid, a scoring answer, a planner status."""
    import rospy

    from hip_msgs.msg import CostGrid, EpisodeStatus
    from hip_msgs.srv import ScoreTrajectories

    checks = {}
    for name, topic, kind in [
        ("costmap_publishes", "/hip_costmap/cost", CostGrid),
        ("planner_publishes", "/hip_planner/status", EpisodeStatus),
    ]:
        try:
            rospy.wait_for_message(topic, kind, timeout=20.0)
            checks[name] = True
        except rospy.ROSException:
            checks[name] = False
    try:
        score = rospy.ServiceProxy("/hip_scoring/score_trajectories", ScoreTrajectories)
        reply = score(num_trajectories=1, horizon=10, positions=[0.1 * i for i in range(20)])
        checks["scoring_answers"] = True
        checks["scoring_success"] = bool(reply.success)
        checks["scoring_message"] = reply.message
    except rospy.ServiceException as error:
        checks["scoring_answers"] = False
        checks["scoring_message"] = str(error)
    return checks


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--messages", type=int, default=20_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "fuzz.json")
    args = parser.parse_args()

    import genpy
    import roslaunch
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from geometry_msgs.msg import PoseStamped, Twist
    from move_base_msgs.msg import MoveBaseActionGoal, MoveBaseActionResult
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import Image, PointCloud2
    from std_srvs.srv import Empty

    from hip_eval.episode import bringup
    from hip_msgs.srv import ResetEpisode, ScoreTrajectories

    uuid = roslaunch.rlutil.get_or_generate_uuid(None, False)
    roslaunch.configure_logging(uuid)
    launch_file = str(bringup() / "launch" / "sim.launch")
    launch = roslaunch.parent.ROSLaunchParent(
        uuid,
        [(launch_file, ["world:=tiny", "layout_seed:=0", "lockstep:=false", "goal_x:=8.0"])],
        is_core=True,
    )
    launch.start()
    rng = np.random.default_rng(args.seed)
    sent: dict[str, int] = {}
    started = time.time()
    try:
        rospy.init_node("hip_fuzz", disable_signals=True)
        for service in (
            "/hip_scoring/score_trajectories",
            "/husky_sim/reset",
            "/hip_costmap/reset",
        ):
            rospy.wait_for_service(service, timeout=60.0)
        before = node_pids(NODES, "/hip_fuzz")
        pubs = {
            "cloud": rospy.Publisher("/lidar/points", PointCloud2, queue_size=50),
            "rgb": rospy.Publisher("/camera/rgb/image_raw", Image, queue_size=50),
            "depth": rospy.Publisher("/camera/depth/image_raw", Image, queue_size=50),
            "goal": rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=50),
            "twist": rospy.Publisher("/cmd_vel", Twist, queue_size=50),
            "action_goal": rospy.Publisher("/move_base/goal", MoveBaseActionGoal, queue_size=50),
            "clock": rospy.Publisher("/clock", Clock, queue_size=10),
        }
        results: dict[str, int] = {}  # action goal id -> its terminal status
        rospy.Subscriber(
            "/move_base/result",
            MoveBaseActionResult,
            lambda m: results.__setitem__(m.status.goal_id.id, m.status.status),
            queue_size=1000,
        )
        unreported = {"action_goal_without_result": 0, "request_refused_without_reason": 0}

        def call(service, request):
            reply = service(request)
            if not getattr(reply, "success", True) and not reply.message:
                unreported["request_refused_without_reason"] += 1

        time.sleep(2.0)  # connections
        score = rospy.ServiceProxy("/hip_scoring/score_trajectories", ScoreTrajectories)
        reset = rospy.ServiceProxy("/husky_sim/reset", ResetEpisode)
        costmap_reset = rospy.ServiceProxy("/hip_costmap/reset", Empty)
        makers = {
            "cloud": lambda: pubs["cloud"].publish(fuzz_cloud(rng)),
            "rgb": lambda: pubs["rgb"].publish(fuzz_image(rng, depth=False)),
            "depth": lambda: pubs["depth"].publish(fuzz_image(rng, depth=True)),
            "goal": lambda: pubs["goal"].publish(fuzz_goal(rng)),
            "twist": lambda: pubs["twist"].publish(fuzz_twist(rng)),
            "score_request": lambda: call(score, fuzz_score_request(rng)),
            "reset_request": lambda: call(reset, fuzz_reset_request(rng)),
            "costmap_reset": lambda: costmap_reset(),
            "action_goal": lambda: pubs["action_goal"].publish(
                fuzz_action_goal(rng, sent.get("action_goal", 0))
            ),
            "clock": lambda: pubs["clock"].publish(fuzz_clock(rng, rospy.get_time())),
        }
        kinds = list(makers)
        weights = np.array([30, 12, 12, 12, 12, 14, 5, 3, 8, 2], dtype=float)
        refused: dict[str, int] = {}
        for i in range(args.messages):
            kind = kinds[rng.choice(len(kinds), p=weights / weights.sum())]
            try:
                makers[kind]()
            except (
                rospy.ServiceException,
                rospy.ROSSerializationException,
                genpy.SerializationError,
                struct.error,
                ValueError,
                TypeError,
                OverflowError,
            ):
                # the client library or the transport refused it: still sent and counted
                refused[kind] = refused.get(kind, 0) + 1
            sent[kind] = sent.get(kind, 0) + 1
            if i % 200 == 0:
                time.sleep(0.05)  # let the nodes drain their queues now and then
            if i % 1000 == 0:
                print(f"fuzz: {i}/{args.messages} sent", file=sys.stderr, flush=True)
        time.sleep(5.0)  # the last results
        ids = [f"fuzz-{i}" for i in range(sent.get("action_goal", 0))]
        unreported["action_goal_without_result"] = sum(1 for i in ids if i not in results)
        action_outcomes = {}
        names = {v: k for k, v in vars(GoalStatus).items() if isinstance(v, int) and k.isupper()}
        for i in ids:
            if i in results:
                name = names.get(results[i], str(results[i]))
                action_outcomes[name] = action_outcomes.get(name, 0) + 1
        after = node_pids(NODES, "/hip_fuzz")
        checks = after_checks()
    finally:
        launch.shutdown()
    # A node that died counts even if roslaunch respawned it (the costmap's): another pid.
    deaths = sum(1 for n in NODES if before.get(n) is not None and after.get(n) != before[n])
    result = {
        "messages_sent": sum(sent.values()),
        "by_kind": sent,
        "refused_by_client_or_transport": refused,
        "node_deaths": deaths,
        "unreported_refusals": sum(unreported.values()),
        "unreported": unreported,
        "action_goal_results": action_outcomes,
        "pids_before": before,
        "pids_after": after,
        "after_checks": checks,
        "seed": args.seed,
        "seconds": round(time.time() - started, 1),
        "target": {"node_deaths": 0, "unreported_refusals": 0, "messages_sent": ">= 20000"},
        "commit": measured_at(),
        "command": "make fuzz",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
