"""The same episode through ROS: `sim.launch` in lockstep, its outcome from the planner's
status. `python -m hip_eval.ros_episode '<EpisodeSpec as JSON>'` prints the record.

Each episode runs in a process of its own (a roscore, the launch, one rospy node),
so that episodes do not share a master. `compare` runs specs both ways.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from contextlib import contextmanager
from dataclasses import asdict, replace

from hip_eval.episode import (
    OVERRIDES,
    EpisodeSpec,
    bringup,
    run_episode,
    start_and_goal,
    with_phi,
)
from hip_planner import FAILURE_CODES, STATE_CODES


def launch_args(spec: EpisodeSpec, goal_odom: tuple[float, float], extra=()) -> list[str]:
    args = [
        f"world:={spec.world}",
        f"layout_seed:={spec.layout}",
        f"seed:={spec.seed}",
        f"method:={spec.method}",
        f"phi:={with_phi(spec).phi}",
        f"goal_x:={goal_odom[0]:.3f}",
        f"goal_y:={goal_odom[1]:.3f}",
    ]
    if spec.oracle_max_slope is not None:
        args.append(f"oracle_max_slope:={spec.oracle_max_slope:g}")
    if spec.model != "dim_rgbd.pt":
        args.append(f"model:=$(optenv HIP_MODELS_DIR)/{spec.model}")
    for key in ("costmap_variant", "planner_variant"):
        value = getattr(spec, key)
        if "+" in value:
            raise ValueError(
                f"{key} {value!r}: the launch files load one variant file, not several"
            )
        if value:
            args.append(f"{key}:={value}")
    # with_phi states the YAML's phi_unfamiliar, which the launch loads anyway
    loaded = with_phi(replace(spec, phi_unfamiliar=None)).phi_unfamiliar
    overrides = [k for k in OVERRIDES if k != "time_limit" and getattr(spec, k) is not None
                 and not (k == "phi_unfamiliar" and spec.phi_unfamiliar == loaded)]  # fmt: skip
    if overrides:
        raise ValueError(f"{', '.join(overrides)}: set in process only; use a planner variant file")
    return args + list(extra)


@contextmanager
def sim_launch(spec: EpisodeSpec, extra=()):
    """Starts a roscore and sim.launch for the episode; yields start_and_goal(spec):
    (simulator at the start, start state, goal in map, goal in odom)."""
    import roslaunch

    sim, start, goal, goal_odom = start_and_goal(spec)
    uuid = roslaunch.rlutil.get_or_generate_uuid(None, False)
    roslaunch.configure_logging(uuid)
    launch = roslaunch.parent.ROSLaunchParent(
        uuid,
        [(str(bringup() / "launch" / "sim.launch"), launch_args(spec, goal_odom, extra))],
        is_core=True,
    )
    launch.start()
    try:
        yield sim, start, goal, goal_odom
    finally:
        launch.shutdown()


def run_ros_episode(spec: EpisodeSpec, wall_timeout: float = 600.0) -> dict:
    """Runs the episode under ROS in this process (see the module doc) and returns its record."""
    import rospy

    from hip_msgs.msg import EpisodeStatus

    wall = time.time()
    spec = with_phi(spec)  # the record states the phi that ran
    with sim_launch(spec):
        rospy.init_node("hip_ros_episode", disable_signals=True)
        last: list[EpisodeStatus] = []
        rospy.Subscriber("/hip_planner/status", EpisodeStatus, last.append)
        while time.time() - wall < wall_timeout:
            if last and last[-1].state in (EpisodeStatus.SUCCEEDED, EpisodeStatus.FAILED):
                break
            time.sleep(0.1)
    s = last[-1] if last else EpisodeStatus()
    failures = {code: name for name, code in FAILURE_CODES.items()}
    outcomes = {STATE_CODES["succeeded"]: "succeeded", STATE_CODES["failed"]: "failed"}
    return {
        **asdict(spec),
        "success": s.state == EpisodeStatus.SUCCEEDED,
        "outcome": outcomes.get(s.state, "no outcome"),
        "failure": failures.get(s.failure, "none"),
        "message": s.message,
        "time": round(s.elapsed, 3),
        "path_length": round(s.path_length, 3),
        "distance_to_goal": round(s.distance_to_goal, 3),
        "replans": s.replans,
        "wall_s": round(time.time() - wall, 2),
    }


def run_ros_episode_in_process(spec: EpisodeSpec, wall_timeout: float = 600.0) -> dict:
    """run_ros_episode in a child process (a fresh roscore and rospy node each time)."""
    out = subprocess.run(
        [sys.executable, "-m", "hip_eval.ros_episode", json.dumps(asdict(spec))],
        capture_output=True,
        text=True,
        timeout=wall_timeout + 60,
    )
    lines = [line for line in out.stdout.splitlines() if line.startswith("{")]
    if out.returncode != 0 or not lines:
        raise RuntimeError(f"ROS episode failed (rc {out.returncode}): {out.stderr[-2000:]}")
    return json.loads(lines[-1])


def compare(specs: list[EpisodeSpec]) -> list[tuple[dict, dict]]:
    """(in-process record, ROS record) for each spec."""
    return [(run_episode(s), run_ros_episode_in_process(s)) for s in specs]


if __name__ == "__main__":
    record = run_ros_episode(EpisodeSpec(**json.loads(sys.argv[1])))
    print(json.dumps(record), flush=True)
