#!/usr/bin/env python3
"""make bench-planner: one replanning step of hip_planner_node against its learner call.

Writes bench/results/planner.json. Runs the whole stack (sim.launch, lockstep,
HIP with the shipped models) on two scenes and reads the timings hip_planner_node
measures at each replan and publishes in its status:

- plan_cycle_ms: one full replanning step for K = 200: the library placed at the
  robot, the scoring service call, the costmap lookups of all 200 x H positions,
  the cost-to-go, the directive cost, the combination and the argmin (publishing
  excluded).
- learner_call_ms: the scoring service call alone (request out, 200 scores back),
  measured inside the same step.

Medians over the replans of one episode (the first is left out: the learner
warms up). Target: plan_cycle_ms <= 1.2 * learner_call_ms + 2. Scenes: the demo's
episode on the sparse world (the top-level figures) and a dense development
episode (`dense`), where the cost grid and the cost-to-go have the most to do.
Each scene runs in a process of its own (a process holds one ROS node).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REPLANS = 30
# name: (world, layout, seed, what it is)
SCENES = {
    "sparse": ("in_distribution_sparse", 100, 0, "the demo's episode (a goal 16.8 m away)"),
    "dense": ("in_distribution", 50, 0, "a dense development layout"),
}


def measure(scene: str) -> dict:
    """The medians of one scene's hybrid replans."""
    import numpy as np
    import rospy

    from hip_eval.episode import EpisodeSpec
    from hip_eval.ros_episode import sim_launch
    from hip_msgs.msg import EpisodeStatus
    from hip_planner import DEFAULT_PHI

    world, layout, seed, what = SCENES[scene]
    # at the paper's phi*, its ramp to 0.95 (variant ramp_v5): the workload
    # bench/results/planner.json measured (hip_planner.yaml's phi and phi_unfamiliar have
    # changed since)
    spec = EpisodeSpec(world, layout, seed, "hip", phi=DEFAULT_PHI, planner_variant="ramp_v5")
    samples: dict[int, tuple[float, float]] = {}
    last = EpisodeStatus()
    with sim_launch(spec):
        rospy.init_node("hip_bench_planner", disable_signals=True)

        def on_status(msg: EpisodeStatus) -> None:
            nonlocal last
            last = msg
            if msg.replans > 1 and math.isfinite(msg.learner_call_ms) and msg.learner_available:
                samples[msg.replans] = (msg.plan_cycle_ms, msg.learner_call_ms)

        rospy.Subscriber("/hip_planner/status", EpisodeStatus, on_status)
        deadline = time.time() + 300
        while time.time() < deadline and len(samples) < REPLANS:
            if last.state in (EpisodeStatus.SUCCEEDED, EpisodeStatus.FAILED):
                break
            time.sleep(0.2)
    if len(samples) < 5:
        sys.exit(f"bench-planner: {scene}: only {len(samples)} hybrid replans ({last.message})")
    plan, call = np.array(list(samples.values())).T
    plan_ms, call_ms = float(np.median(plan)), float(np.median(call))
    return {
        "plan_cycle_ms": round(plan_ms, 2),
        "learner_call_ms": round(call_ms, 2),
        "overhead_ms": round(float(np.median(plan - call)), 2),
        "ratio": round(plan_ms / call_ms, 3),
        "replans": len(samples),
        "meets_target": bool(plan_ms <= 1.2 * call_ms + 2.0),
        "scene": f"{world} layout {layout}, seed {seed}: {what}",
    }


def main() -> None:
    from timing import measured_at

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", choices=sorted(SCENES), help="measure one scene, print JSON")
    args = parser.parse_args()
    if args.scene:
        print("RESULT " + json.dumps(measure(args.scene)), flush=True)
        return
    scenes = {}
    for scene in SCENES:
        run = subprocess.run([sys.executable, __file__, "--scene", scene], check=True,
                             stdout=subprocess.PIPE, text=True)  # fmt: skip
        line = next(x for x in run.stdout.splitlines() if x.startswith("RESULT "))
        scenes[scene] = json.loads(line[len("RESULT ") :])
    result = {
        **{k: v for k, v in scenes["sparse"].items() if k != "scene"},
        "target": {"plan_cycle_ms": "<= 1.2 * learner_call_ms + 2"},
        "meets_target": all(s["meets_target"] for s in scenes.values()),
        "scenes": scenes,
        "setup": "sim.launch lockstep, K = 200, H = 10, scoring service with 1 torch thread; "
        "the top-level figures are the sparse scene's",
        "commit": measured_at(),
        "command": "make bench-planner",
    }
    out = ROOT / "bench" / "results" / "planner.json"
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    import signal

    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    main()
