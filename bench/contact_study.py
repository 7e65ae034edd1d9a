#!/usr/bin/env python3
"""Where do HIP's mapped collisions come from? Runs a condition on the development
layouts (50-59 only) and describes every contact with a rigid part.

    tools/run.sh python bench/contact_study.py [--condition hip] [--episodes 100] \
        [--worlds in_distribution out_of_distribution] [--out /tmp/contacts.jsonl]

For each contact it writes one JSON line and then prints the counts by cause:
- `recovering`: recovery was backing the robot up;
- `plan_hits`: the plan the PID followed itself passes the touched part with the
  Husky's real body (0.99 x 0.67 m, the simulator's truth): the planner chose it;
  of these, `seen` when the dense check of the padded footprint finds lethal cells of
  the grid of the last replan under it, and the planner's own lethal count for it;
- `tracking`: the plan clears the part and the robot left it (its distance from the
  plan's path, the tracking error).
"""

from __future__ import annotations

import argparse
import json
import math
from collections import Counter

import numpy as np

from hip_costmap import LETHAL_COST
from hip_eval import campaign
from hip_eval.episode import run_episode
from hip_eval.world_stats import footprint_distance
from hip_learner.frames import pose_of, to_world_frame

BODY = (0.99, 0.67)  # m, the Husky's footprint with its wheels
CHASSIS = (0.987, 0.571)  # m, what touches in husky_sim (HuskyGeometry's chassis box)
PADDED = (1.19, 0.87)  # m, hip_planner.yaml's footprint


def rectangle_points(positions, start_yaw: float, size, step=0.05, start=None) -> np.ndarray:
    """(N, 2) points filling the rectangle `size` at every position along its heading (from
    the one before, or `start`; the first's is start_yaw without a start)."""
    along = np.arange(-size[0] / 2, size[0] / 2 + 1e-9, step)
    across = np.arange(-size[1] / 2, size[1] / 2 + 1e-9, step)
    a, b = (g.ravel() for g in np.meshgrid(along, across))
    out, heading, previous = [], start_yaw, None if start is None else np.asarray(start)
    for p in positions:
        if previous is not None and np.linalg.norm(p - previous) > 0.01:
            heading = math.atan2(*(p - previous)[::-1])
        previous = p
        c, s = math.cos(heading), math.sin(heading)
        out.append(np.stack([p[0] + a * c - b * s, p[1] + a * s + b * c], 1))
    return np.concatenate(out)


def lethal_under(points: np.ndarray, grid) -> int:
    raw, origin, resolution = grid
    ij = np.floor((points - origin) / resolution).astype(int)
    inside = (
        (ij[:, 0] >= 0) & (ij[:, 1] >= 0) & (ij[:, 0] < raw.shape[1]) & (ij[:, 1] < raw.shape[0])
    )
    cells = {tuple(c) for c in ij[inside] if raw[c[1], c[0]] == LETHAL_COST}
    return len(cells)


def near_lethal(grid, xy, map_odom, info, radius=1.5) -> dict:
    """The grid's lethal cells within `radius` of the robot, by what lies under them."""
    raw, origin, resolution = grid
    rows, cols = np.nonzero(raw == LETHAL_COST)
    cells = to_world_frame(origin + resolution * (np.stack([cols, rows], 1) + 0.5), map_odom)
    cells = cells[np.linalg.norm(cells - np.asarray(xy), axis=1) < radius]
    out = {"rigid": 0, "grass": 0, "other": 0}
    if not len(cells):
        return out
    classes = info.classes
    near = [p for p in info.primitives if np.hypot(*(p.base[:2] - np.asarray(xy))) < radius + 3]
    rigid = [p for p in near if p.rigid]
    grass = [p for p in near if not classes[p.class_index].rigid]
    on_rigid = (
        footprint_distance(cells, rigid).min(0) <= resolution
        if rigid
        else np.zeros(len(cells), bool)
    )
    on_grass = (
        footprint_distance(cells, grass).min(0) <= resolution
        if grass
        else np.zeros(len(cells), bool)
    )
    out["rigid"] = int(on_rigid.sum())
    out["grass"] = int((on_grass & ~on_rigid).sum())
    out["other"] = int((~on_grass & ~on_rigid).sum())
    return out


def describe(ctx, spec, info) -> dict:
    sim, nav, event = ctx["sim"], ctx["navigator"], ctx["event"]
    state, odom = sim.state(), sim.odometry()
    map_odom = pose_of(sim.map_to_odom())
    touched = info.primitives[event.part]
    plan = np.asarray(nav.plan())
    costs, index = nav.last_costs()
    row = {"world": spec.world, "layout": spec.layout, "seed": spec.seed,
           "t": round(nav.status.elapsed, 2), "mapped": bool(ctx["mapped"]),
           "label": event.label, "recovering": bool(nav.status.recovering),
           "v": round(state.forward_speed, 2), "w": round(state.yaw_rate, 2),
           "clear": int((costs[:, 5] == 0).sum()), "admissible": int(costs[:, 6].sum()),
           "chosen_lethal": int(costs[index, 5]), "chosen_admissible": bool(costs[index, 6]),
           "min_lethal": int(costs[:, 5].min())}  # fmt: skip
    if ctx["grid_at_replan"] is not None:
        row["near_lethal"] = near_lethal(ctx["grid_at_replan"], (state.x, state.y), map_odom, info)
    # Where the part is from the robot, in its frame (0: ahead, 90: left).
    bearing = math.degrees(
        math.atan2(touched.base[1] - state.y, touched.base[0] - state.x) - state.yaw
    )
    row["bearing"] = round((bearing + 180) % 360 - 180)
    # The chassis where it is: how far from the part's footprint (> 0: the part's body
    # reaches past its footprint, or the chassis is tilted).
    chassis = rectangle_points(np.array([[state.x, state.y]]), state.yaw, CHASSIS, 0.02)
    row["chassis_clearance"] = round(float(footprint_distance(chassis, [touched]).min()), 3)
    row["part"] = [touched.shape, round(touched.radius, 2), round(touched.base[2], 2),
                   round(touched.height, 2)]  # fmt: skip
    if len(plan) and ctx["pose_at_replan"] is not None:
        x0, y0, yaw0 = ctx["pose_at_replan"]
        path = np.vstack([[x0, y0], plan])
        seg = np.diff(path, axis=0)
        rel = np.array([odom.x, odom.y]) - path[:-1]
        t = np.clip((rel * seg).sum(1) / np.maximum((seg**2).sum(1), 1e-12), 0, 1)
        row["tracking_error"] = round(
            float(np.min(np.linalg.norm(rel - t[:, None] * seg, axis=1))), 3
        )
        body = to_world_frame(rectangle_points(path, yaw0, BODY), map_odom)
        row["plan_clearance"] = round(float(footprint_distance(body, [touched]).min()), 3)
        if ctx["grid_at_replan"] is not None:
            row["dense_lethal"] = lethal_under(
                rectangle_points(plan, yaw0, PADDED, start=(x0, y0)), ctx["grid_at_replan"]
            )
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--condition", default="hip")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--worlds", nargs="+", default=["in_distribution", "out_of_distribution"])
    parser.add_argument("--out", default="/tmp/contacts.jsonl")
    parser.add_argument("--history", action="store_true",
                        help="print every replan before an episode's first mapped contact")
    args = parser.parse_args()
    specs = campaign.episodes(args.worlds, [args.condition], args.episodes, first_layout=50)
    assert all(50 <= s.layout <= 59 for s in specs), "development layouts only"
    counts: Counter = Counter()
    with open(args.out, "w") as out:
        for spec in specs:
            from hip_eval.episode import simulator

            info = simulator(spec.world, spec.layout).world_info()
            rows, replans = [], []

            def on_event(ctx, spec=spec, info=info, rows=rows):
                if ctx["event"].type == "contact":
                    rows.append(describe(ctx, spec, info))

            def on_replan(ctx, replans=replans):
                costs, index = ctx["navigator"].last_costs()
                if not len(costs):
                    return False
                state = ctx["sim"].state()
                replans.append((round(ctx["navigator"].status.elapsed, 1),
                                round(ctx["sim"].rigid_clearance(state.x, state.y), 2),
                                int((costs[:, 5] == 0).sum()), int(costs[:, 5].min()),
                                int(costs[index, 5]), int(costs[:, 6].sum()),
                                ctx["navigator"].status.message[:60]))  # fmt: skip

            record = run_episode(spec, on_event=on_event,
                                 on_replan=on_replan if args.history else None)  # fmt: skip
            first = next((r for r in rows if r["mapped"]), None)
            if args.history and first:
                print("  replans (t, centre clearance, clear, least, chosen lethal, admissible, "
                      "status) up to the first mapped contact at", first["t"])  # fmt: skip
                for line in replans:
                    if line[0] <= first["t"]:
                        print("   ", *line)
            for row in rows:
                row["outcome"] = record["failure"] or "succeeded"
                out.write(json.dumps(row) + "\n")
                if not row["mapped"]:
                    cause = "unmapped"
                elif row["recovering"]:
                    cause = "recovering"
                elif row.get("plan_clearance", 1) <= 0:
                    cause = "plan_hits," + ("seen" if row.get("dense_lethal") else "unseen")
                    cause += ",planner_lethal" if row["chosen_lethal"] else ",planner_clear"
                else:
                    cause = "tracking"
                counts[(spec.world, cause)] += 1
            out.flush()
            print(spec.world, spec.layout, spec.seed, record["outcome"], len(rows), "contacts",
                  sum(r["mapped"] for r in rows), "mapped", flush=True)  # fmt: skip
    for key, n in sorted(counts.items()):
        print(*key, n)


if __name__ == "__main__":
    main()
