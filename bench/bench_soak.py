#!/usr/bin/env python3
"""make soak: the real-time stack for `--minutes` (30) with goals from a seeded script.

Starts sim.launch free running (HIP, the in-distribution world, development layout
`--layout` 50) and plays what a user does from rviz: a goal on /move_base_simple/goal
(map frame, 8-25 m from the robot, inside the geofence, clear of rigid parts), the
next one when the planner's status says the last ended, and every `--reset-every`
goals (and after a capsize) a simulator reset to a seeded start. It samples every
node's resident memory (/proc) each 10 s and reads the costmap's 10-s reports
(insert ms, voxels) and every ERROR/FATAL line from /rosout.

Writes bench/results/soak.json: goals sent / reached / failed by reason, per-node
RSS at the start, after 5 minutes and at the end, costmap insert_ms at the start
and end, every report (wall s, insert ms, voxels, where the robot was, and how many
passable and rigid parts lie within the LiDAR's 10 m there, so that a slower late
window can be told apart from a grassier one: `scene`), and the summary fields
rss_growth_max (largest end / 5-minute RSS over the nodes; target <= 1.10), beside it
every 10-s RSS sample (`rss_series`) and each node's growth over the run's second half
(`rss_growth_second_half`, end / half-time RSS) and its trend there
(`rss_trend_mb_per_min`, least squares): a leak keeps growing to the end, an allocator
high-water mark after a peak stays level,
insert_ms_ratio (mean of the last 5 minutes' reports over the first 5 minutes';
target <= 1.2), node_restarts (a node that died or
changed process; target 0) and error_lines (target 0).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import time
from pathlib import Path

import numpy as np
from ros_nodes import node_pids
from timing import measured_at

ROOT = Path(__file__).resolve().parents[1]
NODES = ["/husky_sim", "/hip_costmap", "/hip_scoring", "/hip_planner"]
REPORT = re.compile(r"insert ([0-9.]+) ms\).*?(\d+) voxels")


def rss_mb(pid: int | None) -> float | None:
    if pid is None:
        return None
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return round(int(line.split()[1]) / 1024.0, 1)
    except OSError:
        return None
    return None


def trend(points: list[tuple[float, float | None]]) -> float | None:
    """MB per minute of the least-squares line through (wall s, MB) samples; None with
    fewer than two."""
    known = [(t, mb) for t, mb in points if mb is not None]
    if len(known) < 2:
        return None
    t, mb = np.asarray(known, dtype=float).T
    return round(float(np.polyfit(t / 60.0, mb, 1)[0]), 4)


def pick_goal(sim, rng, x: float, y: float) -> tuple[float, float]:
    x0, x1, y0, y1 = sim.world_info().geofence
    for _ in range(10000):
        gx, gy = rng.uniform(x0 + 1, x1 - 1), rng.uniform(y0 + 1, y1 - 1)
        if 8.0 <= math.hypot(gx - x, gy - y) <= 25.0 and sim.rigid_clearance(gx, gy) > 1.5:
            return float(gx), float(gy)
    raise RuntimeError("no goal 8-25 m from the robot")


def mean(values: list[float]) -> float | None:
    return round(float(np.mean(values)), 3) if values else None


def parts_near(info, x: float, y: float, radius: float = 10.0) -> dict:
    """The passable and rigid parts whose base lies within `radius` of (x, y)."""
    near = {"passable": 0, "rigid": 0}
    for p in info.primitives:
        if math.hypot(p.base[0] - x, p.base[1] - y) <= radius:
            near["rigid" if p.rigid else "passable"] += 1
    return near


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=30.0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--layout", type=int, default=50)
    parser.add_argument("--reset-every", type=int, default=5)
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "soak.json")
    args = parser.parse_args()
    commit = measured_at()  # the code the stack starts with (the tree may move on meanwhile)

    import roslaunch
    import rospy
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Odometry
    from rosgraph_msgs.msg import Log

    import husky_sim
    from hip_eval.episode import bringup, world_file
    from hip_msgs.msg import EpisodeStatus
    from hip_msgs.srv import ResetEpisode
    from hip_planner import FAILURE_CODES

    failure_names = {code: name for name, code in FAILURE_CODES.items()}

    world = "in_distribution"
    sim = husky_sim.Simulator(str(world_file(world)), args.layout)  # for goals only
    uuid = roslaunch.rlutil.get_or_generate_uuid(None, False)
    roslaunch.configure_logging(uuid)
    launch = roslaunch.parent.ROSLaunchParent(
        uuid,
        [
            (
                str(bringup() / "launch" / "sim.launch"),
                [f"world:={world}", f"layout_seed:={args.layout}", "lockstep:=false"],
            )
        ],
        is_core=True,
    )
    launch.start()
    rng = np.random.default_rng(args.seed)
    goals = {"sent": 0, "reached": 0, "failed": {}, "resets": 0}
    reports: list[tuple[float, float, int, float, float]] = []  # wall s, ms, voxels, x, y
    errors: list[str] = []
    samples: list[tuple[float, dict]] = []  # (wall s, {node: rss MB})
    statuses: list[EpisodeStatus] = []
    truth: list[Odometry] = []

    def on_log(msg: Log) -> None:
        if msg.name == "/hip_costmap":
            match = REPORT.search(msg.msg)
            if match:
                at = truth[-1].pose.pose.position if truth else None
                x, y = (at.x, at.y) if at else (math.nan, math.nan)
                reports.append((time.time() - start, float(match[1]), int(match[2]), x, y))
        if msg.level >= Log.ERROR and msg.name != "/hip_soak":
            errors.append(f"{msg.name}: {msg.msg}"[:300])

    start = time.time()
    try:
        rospy.init_node("hip_soak", disable_signals=True)
        rospy.wait_for_service("/hip_scoring/score_trajectories", timeout=120.0)
        rospy.Subscriber("/rosout_agg", Log, on_log, queue_size=100)
        rospy.Subscriber("/hip_planner/status", EpisodeStatus, statuses.append, queue_size=10)
        rospy.Subscriber("/ground_truth/odom", Odometry, truth.append, queue_size=1)
        goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        reset = rospy.ServiceProxy("/husky_sim/reset", ResetEpisode)
        while goal_pub.get_num_connections() < 2 or not truth:  # planner and simulator
            time.sleep(0.1)
        start = time.time()
        reports.clear()
        pids = node_pids(NODES, "/hip_soak")
        first_pids = dict(pids)
        restarts = 0
        next_sample = 0.0
        active_since = None
        scheduled_resets = 0
        while time.time() - start < 60.0 * args.minutes:
            now = time.time() - start
            if now >= next_sample:
                current = node_pids(NODES, "/hip_soak")
                restarts += sum(1 for n in NODES if current[n] != pids[n])
                pids = current
                samples.append((now, {n: rss_mb(pids[n]) for n in NODES}))
                next_sample += 10.0
            last = statuses[-1] if statuses else None
            ended = last is not None and last.state in (
                EpisodeStatus.SUCCEEDED,
                EpisodeStatus.FAILED,
            )
            if active_since is not None and ended and last.header.stamp.to_sec() > active_since:
                if last.state == EpisodeStatus.SUCCEEDED:
                    goals["reached"] += 1
                else:
                    reason = failure_names.get(last.failure, "other")
                    goals["failed"][reason] = goals["failed"].get(reason, 0) + 1
                active_since = None
            if active_since is None:
                # A reset every reset_every goals, and after a capsize (as a user would).
                due = goals["sent"] // args.reset_every > scheduled_resets
                if due or (last is not None and last.failure == EpisodeStatus.CAPSIZED):
                    scheduled_resets += due
                    reply = reset(seed=int(rng.integers(0, 1 << 31)), use_pose=False)
                    goals["resets"] += 1
                    if not reply.success:
                        errors.append(f"reset refused: {reply.message}")
                    time.sleep(1.0)
                pose = truth[-1].pose.pose.position
                gx, gy = pick_goal(sim, rng, pose.x, pose.y)
                goal = PoseStamped()
                goal.header.frame_id = "map"
                goal.header.stamp = rospy.Time.now()
                goal.pose.position.x, goal.pose.position.y = gx, gy
                goal.pose.orientation.w = 1.0
                active_since = rospy.Time.now().to_sec()
                goal_pub.publish(goal)
                goals["sent"] += 1
                print(f"soak: {now / 60:.1f} min, goal {goals['sent']}: {goals}", file=sys.stderr)
            time.sleep(0.2)
        final = {n: rss_mb(pids[n]) for n in NODES}
    finally:
        launch.shutdown()

    def rss_at(minute: float) -> dict:
        after = [s for t, s in samples if t >= 60.0 * minute]
        return after[0] if after else samples[-1][1]

    at5 = rss_at(5.0)
    growth = {n: round(final[n] / at5[n], 3) if final[n] and at5.get(n) else None for n in NODES}
    half = rss_at(0.5 * args.minutes)
    second_half = {
        n: round(final[n] / half[n], 3) if final[n] and half.get(n) else None for n in NODES
    }
    duration = 60.0 * args.minutes
    early = [ms for t, ms, *_ in reports if t <= 300.0]
    late = [ms for t, ms, *_ in reports if t >= duration - 300.0]
    info = sim.world_info()
    series = [
        {"t": round(t, 1), "insert_ms": ms, "voxels": voxels, "x": round(x, 2),
         "y": round(y, 2), **parts_near(info, x, y)}
        for t, ms, voxels, x, y in reports if math.isfinite(x)
    ]  # fmt: skip

    def scene(first: float, last: float) -> dict:
        window = [r for r in series if first <= r["t"] <= last]
        return {key: mean([r[key] for r in window]) for key in ("insert_ms", "passable", "rigid")}

    result = {
        "minutes": args.minutes,
        "goals": goals,
        "rss_mb": {"start": samples[0][1], "at_5_min": at5, "end": final},
        "rss_growth": growth,
        "rss_growth_max": max((g for g in growth.values() if g is not None), default=None),
        "rss_growth_second_half": second_half,
        "rss_trend_mb_per_min": {
            n: trend([(t, s[n]) for t, s in samples if t >= 30.0 * args.minutes]) for n in NODES
        },
        "rss_series": [{"t": round(t, 1), **s} for t, s in samples],
        "insert_ms": {"start": mean(early), "end": mean(late)},
        "insert_ms_ratio": round(mean(late) / mean(early), 3) if early and late else None,
        "voxels": {
            "start": reports[0][2] if reports else None,
            "end": reports[-1][2] if reports else None,
        },
        # The first and last 5 minutes: insert time and the parts within 10 m of the robot.
        "scene": {
            "first_5_min": scene(0.0, 300.0),
            "last_5_min": scene(duration - 300.0, duration),
        },
        "reports": series,
        "node_restarts": restarts + sum(1 for n in NODES if first_pids[n] is None),
        "error_lines": len(errors),
        "errors": errors[:20],
        "seed": args.seed,
        "layout": args.layout,
        "target": {
            "rss_growth_max": "<= 1.10",
            "insert_ms_ratio": "<= 1.2",
            "node_restarts": 0,
            "error_lines": 0,
        },
        "commit": commit,
        "command": "make soak",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
