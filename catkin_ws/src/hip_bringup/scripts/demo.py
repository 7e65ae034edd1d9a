#!/usr/bin/env python3
"""The main job: HIP drives the simulated Husky to a goal at least 10 m away.

Starts sim.launch (lockstep, headless) with the shipped models, draws a seeded
goal inside the geofence, away from obstacles and at least --min-distance from
the seeded start, prints progress once per replan (distance to goal, replans,
the chosen plan's cost terms), then the outcome, and writes a top-down PNG of
the episode: the world, the driven path, the last costmap and the library at
one replan coloured by total cost.

    python demo.py [--world in_distribution_sparse] [--layout 100] [--seed 0] [--method hip]
                   [--out PNG]
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import threading
import time
from pathlib import Path

import numpy as np
import rospy
from nav_msgs.msg import OccupancyGrid, Odometry
from visualization_msgs.msg import MarkerArray

from hip_eval import episode, ros_episode
from hip_learner.frames import to_world_frame
from hip_msgs.msg import EpisodeStatus


class Recorder:
    def __init__(self):
        self.lock = threading.Lock()
        self.path, self.status, self.grid, self.library = [], None, None, None
        rospy.Subscriber("/ground_truth/odom", Odometry, self.on_odom, queue_size=50)
        rospy.Subscriber("/hip_planner/status", EpisodeStatus, self.on_status, queue_size=10)
        rospy.Subscriber("/hip_costmap/grid", OccupancyGrid, self.on_grid, queue_size=1)
        rospy.Subscriber("/hip_planner/library", MarkerArray, self.on_library, queue_size=1)

    def on_odom(self, msg):
        with self.lock:
            self.path.append((msg.pose.pose.position.x, msg.pose.pose.position.y))

    def on_status(self, msg):
        with self.lock:
            new = self.status is None or (msg.replans, msg.state) != (
                self.status.replans,
                self.status.state,
            )
            if new:
                c = msg.chosen
                terms = (
                    f"  plan #{c.index}: {c.total:7.2f} = directive {c.directive:5.1f} + learned "
                    f"{c.learned:7.2f} (x{1 - msg.phi:.2f}) + costmap {c.costmap:6.3f} "
                    f"(x{msg.phi:.2f})"
                    if math.isfinite(msg.phi)
                    else ""
                )
                degraded = "" if msg.learner_available else "  [costmap only]"
                print(
                    f"[demo] t={msg.elapsed:5.1f} s  to goal {msg.distance_to_goal:5.1f} m  "
                    f"replans {msg.replans:3d}{terms}"
                    f"{degraded}",
                    flush=True,
                )
            self.status = msg

    def on_grid(self, msg):
        with self.lock:
            self.grid = msg

    def on_library(self, msg):
        with self.lock:
            if self.library is None or len(self.path) % 5 == 0:
                self.library = msg


def draw(out: Path, sim, start, goal, recorder: Recorder, status: EpisodeStatus):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from husky_sim.pictures import draw_world

    fig, ax = plt.subplots(figsize=(8, 8), dpi=120)
    draw_world(ax, sim.world_info())
    odom_in_map = (start.x, start.y, start.yaw)  # the odom frame starts at the start pose
    if recorder.grid is not None:
        g = recorder.grid
        data = np.array(g.data, dtype=float).reshape(g.info.height, g.info.width)
        rgba = np.zeros(data.shape + (4,))
        rgba[data >= 99] = (0, 0, 0, 0.85)
        inflated = (data > 0) & (data < 99)
        rgba[inflated] = np.stack(
            [np.zeros(inflated.sum())] * 3 + [0.15 + 0.5 * data[inflated] / 98], 1
        )
        # The grid is axis-aligned in odom, the start pose's frame: rotate it into the map.
        from matplotlib.transforms import Affine2D

        ox, oy = g.info.origin.position.x, g.info.origin.position.y
        res = g.info.resolution
        image = ax.imshow(
            rgba,
            origin="lower",
            extent=(ox, ox + res * g.info.width, oy, oy + res * g.info.height),
            interpolation="nearest",
        )
        to_map_frame = Affine2D().rotate(start.yaw).translate(start.x, start.y)
        image.set_transform(to_map_frame + ax.transData)
    if recorder.library is not None:
        for m in recorder.library.markers:
            if m.ns != "library":  # the total; the other namespaces colour by one term
                continue
            pts = to_world_frame(np.array([(p.x, p.y) for p in m.points]), odom_in_map)
            ax.plot(
                pts[:, 0],
                pts[:, 1],
                color=(m.color.r, m.color.g, m.color.b),
                linewidth=2.5 if m.scale.x > 0.05 else 0.6,
                alpha=0.9,
            )
    path = np.array(recorder.path)
    if len(path):
        ax.plot(path[:, 0], path[:, 1], color="red", linewidth=2, label="driven path")
    ax.plot(
        start.x,
        start.y,
        "o",
        color="white",
        markeredgecolor="black",
        markersize=9,
        label="start",
    )
    ax.plot(*goal, "*", color="yellow", markeredgecolor="black", markersize=16, label="goal")
    margin = 8
    xs = [start.x, goal[0]] + (list(path[:, 0]) if len(path) else [])
    ys = [start.y, goal[1]] + (list(path[:, 1]) if len(path) else [])
    ax.set_xlim(min(xs) - margin, max(xs) + margin)
    ax.set_ylim(min(ys) - margin, max(ys) + margin)
    outcome = {EpisodeStatus.SUCCEEDED: "goal reached", EpisodeStatus.FAILED: "failed"}.get(
        status.state, "stopped"
    )
    ax.set_title(
        f"{status.method}{f' (phi {status.phi:.2f})' if math.isfinite(status.phi) else ''}: "
        f"{outcome} after {status.elapsed:.1f} s, "
        f"{status.path_length:.1f} m; library coloured by total cost (blue low, red high)",
        fontsize=8,
    )
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    # The sparse world, where the shipped models were trained and the sparse campaign
    # ran: layout 100 of the dense benchmark worlds is an evaluation layout, run once.
    parser.add_argument("--world", default="in_distribution_sparse")
    parser.add_argument("--layout", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--method", default="hip")
    parser.add_argument("--min-distance", type=float, default=10.0)
    parser.add_argument("--timeout", type=float, default=600.0, help="wall seconds")
    parser.add_argument("--out", type=Path, default=Path("docs/images/demo.png"))
    args = parser.parse_args()

    spec = episode.EpisodeSpec(
        args.world, args.layout, args.seed, args.method, min_goal_distance=args.min_distance
    )
    with ros_episode.sim_launch(spec) as (sim, start, goal, goal_odom):
        print(
            f"[demo] {args.world} layout {args.layout}, seed {args.seed}: start "
            f"({start.x:.1f}, {start.y:.1f}), goal ({goal[0]:.1f}, {goal[1]:.1f}), "
            f"{math.hypot(*goal_odom):.1f} m away; method {args.method}",
            flush=True,
        )
        rospy.init_node("hip_demo", disable_signals=True)
        recorder = Recorder()
        started = time.time()
        while time.time() - started < args.timeout:
            with recorder.lock:
                status = recorder.status
            if status is not None and status.state in (
                EpisodeStatus.SUCCEEDED,
                EpisodeStatus.FAILED,
            ):
                break
            time.sleep(0.2)
        status = recorder.status or EpisodeStatus()
        draw(args.out, sim, start, goal, recorder, status)
        if status.state == EpisodeStatus.SUCCEEDED:
            print(
                f"[demo] goal reached in {status.elapsed:.1f} s (simulated), "
                f"{status.path_length:.1f} m, "
                f"{status.replans} replans; picture: {args.out}"
            )
            code = 0
        else:
            why = status.message or "no outcome before the timeout"
            print(f"[demo] FAILED ({why}) after {status.elapsed:.1f} s; picture: {args.out}")
            code = 1
    sys.exit(code)


if __name__ == "__main__":
    import signal

    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    # A SIGTERM (e.g. from `timeout`) still shuts the launched nodes down.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    main()
