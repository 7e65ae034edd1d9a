#!/usr/bin/env python3
"""Where do a condition's failures end? Replays the failed episodes of a records file
and names the nearest part (by class) within 1 m of where each ended, and how its last
10 s looked to the planner.

    tools/run.sh python bench/failure_sites.py docs/results/development_hard.jsonl learner \
        [--limit 60]

Prints one line per episode (whether the replay ended as recorded, the nearest part
and its distance from the robot's centre to the part's footprint; over the replans of
its last 10 s, the share boxed in, with no trajectory clear of lethal cells, and the
share with the directive region's aim more than 90 degrees off the heading) and the
counts by (world, failure, nearest class within 1 m or "none", boxed in for most of
the last 10 s or not).
"""

from __future__ import annotations

import argparse
import json
import math
from collections import Counter

import husky_sim
from hip_eval import campaign, stats
from hip_eval.episode import run_episode, world_file


def nearest_parts(world: str, layout: int, x: float, y: float) -> list[tuple[float, str]]:
    """(distance to the footprint, class name) of every part on the ground, nearest first."""
    info = husky_sim.Simulator(str(world_file(world)), layout).world_info()
    out = []
    for p in info.primitives:
        cls = info.classes[p.class_index]
        if not (p.rigid or not cls.rigid):  # a canopy
            continue
        radius = p.radius if p.shape != "box" else 0.5 * min(p.length, p.width)
        px, py = p.base[:2]
        out.append((math.hypot(px - x, py - y) - radius, cls.name))
    return sorted(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("records")
    parser.add_argument("condition", help="as hip_eval.stats.condition_name writes it")
    parser.add_argument("--limit", type=int, default=60)
    parser.add_argument("--world", default=None, help="only this world's episodes")
    args = parser.parse_args()
    records = [json.loads(line) for line in open(args.records) if line.strip()]
    failed = [r for r in records if stats.condition_name(r) == args.condition and not r["success"]
              and args.world in (None, r["world"])]  # fmt: skip
    counts: Counter = Counter()
    for r in failed[: args.limit]:
        spec = campaign.spec_of(r)
        replans = []  # (elapsed, boxed in, aim behind) of the library replans

        def on_replan(ctx, replans=replans):
            nav = ctx["navigator"]
            costs, _ = nav.last_costs()
            if len(costs):
                x, y, yaw = ctx["pose"]
                aim = nav.last_aim()
                off = (math.atan2(aim[1] - y, aim[0] - x) - yaw + math.pi) % (2 * math.pi)
                replans.append((nav.status.elapsed, costs[:, 5].min() > 0,
                                abs(off - math.pi) > math.pi / 2))  # fmt: skip

        replay = run_episode(spec, trace=True, on_replan=on_replan)
        x, y = replay["trace"][-1]
        parts = nearest_parts(r["world"], r["layout"], x, y)
        near = parts[0][1] if parts and parts[0][0] < 1.0 else "none"
        same = "as recorded" if replay["failure"] == r["failure"] else "DIFFERS"
        last = [p for p in replans if p[0] >= replay["time"] - 10.0] or [(0, False, False)]
        boxed = sum(p[1] for p in last) / len(last)
        behind = sum(p[2] for p in last) / len(last)
        print(f"{r['world']} {r['layout']} {r['seed']} {replay['failure']} ({same}) at "
              f"{replay['time']:.1f} s: nearest {parts[0][1]} at {parts[0][0]:.2f} m; "
              f"last 10 s boxed in {boxed:.0%}, aim behind {behind:.0%}", flush=True)  # fmt: skip
        counts[(r["world"], replay["failure"], near, "boxed in" if boxed > 0.5 else "-")] += 1
    for key, n in sorted(counts.items()):
        print(*key, n)


if __name__ == "__main__":
    main()
