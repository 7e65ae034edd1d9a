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
the last 10 s or not), each with the means over its episodes' last 10 s of the chosen
trajectories' length (2 s long), the path driven and the net displacement, and the
share of its episodes with a contact.
"""

from __future__ import annotations

import argparse
import json
import math
from collections import defaultdict

import numpy as np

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
    groups: dict[tuple, list[tuple]] = defaultdict(list)
    for r in failed[: args.limit]:
        spec = campaign.spec_of(r)
        replans = []  # (elapsed, boxed in, aim behind, chosen length) of the library replans

        def on_replan(ctx, replans=replans):
            nav = ctx["navigator"]
            costs, _ = nav.last_costs()
            if len(costs):
                x, y, yaw = ctx["pose"]
                aim = nav.last_aim()
                off = (math.atan2(aim[1] - y, aim[0] - x) - yaw + math.pi) % (2 * math.pi)
                plan = np.vstack([[x, y], nav.plan()])
                length = float(np.linalg.norm(np.diff(plan, axis=0), axis=1).sum())
                replans.append((nav.status.elapsed, costs[:, 5].min() > 0,
                                abs(off - math.pi) > math.pi / 2, length))  # fmt: skip

        replay = run_episode(spec, trace=True, on_replan=on_replan)
        x, y = replay["trace"][-1]
        parts = nearest_parts(r["world"], r["layout"], x, y)
        near = parts[0][1] if parts and parts[0][0] < 1.0 else "none"
        same = "as recorded" if replay["failure"] == r["failure"] else "DIFFERS"
        last = [p for p in replans if p[0] >= replay["time"] - 10.0] or [(0, False, False, 0)]
        boxed = sum(p[1] for p in last) / len(last)
        behind = sum(p[2] for p in last) / len(last)
        chosen = sum(p[3] for p in last) / len(last)
        trace = np.asarray(replay["trace"][-100:])  # control steps at 10 Hz: the last 10 s
        driven = float(np.linalg.norm(np.diff(trace, axis=0), axis=1).sum())
        net = float(np.linalg.norm(trace[-1] - trace[0]))
        print(f"{r['world']} {r['layout']} {r['seed']} {replay['failure']} ({same}) at "
              f"{replay['time']:.1f} s: nearest {parts[0][1]} at {parts[0][0]:.2f} m; "
              f"last 10 s boxed in {boxed:.0%}, aim behind {behind:.0%}, chosen "
              f"{chosen:.2f} m, driven {driven:.1f} m, net {net:.1f} m", flush=True)  # fmt: skip
        key = (r["world"], replay["failure"], near, "boxed in" if boxed > 0.5 else "-")
        groups[key].append((chosen, driven, net, replay["contacts"] > 0))
    both: dict[tuple, list[tuple]] = defaultdict(list)
    for key, rows in groups.items():
        both[("both worlds", *key[1:])] += rows
    print("world failure nearest boxed episodes: chosen, driven, net (m), with a contact")
    for key, rows in [*sorted(groups.items()), *sorted(both.items())]:
        means = np.mean(rows, axis=0)
        print(*key, len(rows), ":", *(f"{m:.2f}" for m in means[:3]), f"{means[3]:.0%}")


if __name__ == "__main__":
    main()
