#!/usr/bin/env python3
"""make bench-planner: one replanning step of hip_planner_node against its learner call.

Writes bench/results/planner.json. Runs the whole stack (sim.launch, lockstep,
HIP with the shipped models) on the in-distribution world and reads the timings
hip_planner_node measures at each replan and publishes in its status:

- plan_cycle_ms: one full replanning step for K = 200: the library placed at the
  robot, the scoring service call, the costmap lookups of all 200 x H positions,
  the directive cost, the combination and the argmin (publishing excluded).
- learner_call_ms: the scoring service call alone (request out, 200 scores back),
  measured inside the same step.

Medians over the replans of one episode (the first is left out: the learner
warms up). Target: plan_cycle_ms <= 1.2 * learner_call_ms + 2.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np
import rospy
from timing import measured_at

from hip_eval.episode import EpisodeSpec
from hip_eval.ros_episode import sim_launch
from hip_msgs.msg import EpisodeStatus

ROOT = Path(__file__).resolve().parents[1]
REPLANS = 30


def main() -> None:
    # The demo's episode (in_distribution_sparse layout 100, seed 0: a goal 16.8 m away).
    spec = EpisodeSpec("in_distribution_sparse", 100, 0, "hip")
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
        sys.exit(f"bench-planner: only {len(samples)} hybrid replans measured ({last.message})")
    plan, call = np.array(list(samples.values())).T
    plan_ms, call_ms = float(np.median(plan)), float(np.median(call))
    result = {
        "plan_cycle_ms": round(plan_ms, 2),
        "learner_call_ms": round(call_ms, 2),
        "overhead_ms": round(float(np.median(plan - call)), 2),
        "ratio": round(plan_ms / call_ms, 3),
        "replans": len(samples),
        "target": {"plan_cycle_ms": "<= 1.2 * learner_call_ms + 2"},
        "meets_target": bool(plan_ms <= 1.2 * call_ms + 2.0),
        "setup": "sim.launch lockstep, the demo's episode "
        "(in_distribution_sparse layout 100, seed 0), "
        "K = 200, H = 10, "
        "scoring service with 1 torch thread",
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
