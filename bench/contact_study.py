#!/usr/bin/env python3
"""Where do mapped collisions come from? Runs a condition on the development layouts
(50-59 only), one process a world, and describes every contact with a rigid part.

    tools/run.sh python bench/contact_study.py [--condition hip] [--episodes 100] \
        [--summary bench/results/contact_study.json] [--history]

Each contact is a line of <out>_<world>.jsonl: whether the part was mapped (lethal at
the last replan), recovery backing up, the robot's speeds, the bearing of the part, the
chassis' clearance of its footprint (> 0: a wheel touched), the last plan's lethal
counts (the least of the library, the chosen one's), the plan's clearance of the part
with the simulated body (0.99 x 0.90 m) along it, the tracking error, and the lethal
cells near the robot by what lies under them (rigid part, grass, neither). The summary
names what each episode's first mapped collision came from (first_cause).

With `--boxed`, every replan where no trajectory is clear of lethal cells (boxed in) is
classed by what the lethal cells within 1.5 m mostly are in the simulator's truth
(grass or rigid parts), and the summary gains `boxed`: by outcome, the mean share of an
episode's replans boxed in by each; by class, the boxed replans, the share followed by
a mapped contact within 2 s, and the median of the least learned cost (-log q, capped)
among the least-lethal trajectories, and that cost's ROC AUC for a rigid box against a
grass one: whether the learner tells the two apart, as a response to being boxed in
before the contact would need.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import sys
from collections import Counter

import numpy as np
from timing import measured_at, report

from hip_costmap import LETHAL_COST
from hip_eval import campaign
from hip_eval.episode import lethal_cell_centres, run_episode
from hip_eval.world_stats import footprint_distance
from hip_learner.frames import pose_of, to_world_frame

BODY = (0.987, 0.901)  # m, husky_sim's collision body: chassis length, across the wheels
CHASSIS = (0.987, 0.571)  # m, its chassis box alone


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
    resolution = grid[2]
    cells = lethal_cell_centres(grid, map_odom)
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


def describe(ctx, spec, info, footprint) -> dict:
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
                rectangle_points(plan, yaw0, footprint, start=(x0, y0)), ctx["grid_at_replan"]
            )
    return row


def first_cause(row: dict) -> str:
    """What an episode's first mapped contact came from."""
    if row["recovering"]:
        return "recovery backing up"
    if row["min_lethal"] > 0:  # every trajectory through lethal cells: the rule is blind
        near = row.get("near_lethal", {})
        return (
            "boxed in, mostly grass"
            if near.get("grass", 0) > near.get("rigid", 0)
            else "boxed in, mostly rigid parts"
        )
    if row["chosen_lethal"] > 0:
        return "a lethal trajectory the learner admitted"
    if row.get("plan_clearance", 1) > 0:
        return "the plan clear of it: tracking, turning"
    return "the plan through it, unseen by the body check"


def boxed_kind(ctx, info) -> tuple[str, float] | None:
    """At a replan boxed in: 'grass' or 'rigid' (what the lethal cells within 1.5 m of the
    robot mostly are), and the least learned cost among the least-lethal trajectories."""
    costs, _ = ctx["navigator"].last_costs()
    if not len(costs) or costs[:, 5].min() == 0:
        return None
    sim, grid = ctx["sim"], ctx["costmap"]
    state = sim.state()
    raw = (grid.raw(), grid.origin, grid.resolution)
    near = near_lethal(raw, (state.x, state.y), pose_of(sim.map_to_odom()), info)
    least = costs[costs[:, 5] == costs[:, 5].min()]
    return ("grass" if near["grass"] > near["rigid"] else "rigid"), float(np.min(least[:, 1]))


def boxed_summary(episodes: list[tuple[str, list, list]]) -> dict:
    """episodes: (outcome, every replan as (t, kind or None, least learned), mapped contact
    times)."""
    by_outcome: dict = {}
    for outcome, boxed, _ in episodes:
        entry = by_outcome.setdefault(outcome, {"episodes": 0, "grass": [], "rigid": []})
        entry["episodes"] += 1
        for kind in ("grass", "rigid"):
            entry[kind].append(sum(k == kind for _, k, _ in boxed) / max(len(boxed), 1))
    for entry in by_outcome.values():
        for kind in ("grass", "rigid"):
            entry[f"replans_boxed_by_{kind}"] = round(float(np.mean(entry.pop(kind))), 3)
    by_kind = {}
    for kind in ("grass", "rigid"):
        rows = [(t, learned, hits) for _, boxed, hits in episodes
                for t, k, learned in boxed if k == kind]  # fmt: skip
        followed = [any(t < h <= t + 2.0 for h in hits) for t, _, hits in rows]
        learned = [v for _, v, _ in rows if math.isfinite(v)]
        by_kind[kind] = {
            "replans": len(rows),
            "mapped_contact_within_2_s": round(float(np.mean(followed)), 3) if rows else None,
            "least_learned_median": round(float(np.median(learned)), 2) if learned else None,
        }
    # How well the least learned cost tells a grass box (lower: liked) from a rigid one.
    scored = [(k == "rigid", v) for _, boxed, _ in episodes for _, k, v in boxed
              if k and math.isfinite(v)]  # fmt: skip
    auc = None
    if len({r for r, _ in scored}) == 2:
        from sklearn.metrics import roc_auc_score

        auc = round(float(roc_auc_score([r for r, _ in scored], [v for _, v in scored])), 3)
    return {"by_outcome": by_outcome, "by_kind": by_kind, "rigid_by_learned_cost_auc": auc}


def run_world(
    world: str, condition: str, episodes: int, history: bool, out_path: str, boxed: bool = False
) -> dict:
    from hip_eval.episode import navigator_params, simulator

    specs = campaign.episodes([world], [condition], episodes, first_layout=50)
    assert all(50 <= s.layout <= 59 for s in specs), "development layouts only"
    summary = {"episodes": 0, "succeeded": 0, "with_mapped_collision": 0, "first_causes": Counter()}
    with open(out_path, "w") as out:
        for spec in specs:
            info = simulator(spec.world, spec.layout).world_info()
            params = navigator_params(spec)
            footprint = (params["footprint_length"], params["footprint_width"])
            rows, replans, boxed_at = [], [], []

            def on_event(ctx, spec=spec, info=info, rows=rows, footprint=footprint):
                if ctx["event"].type == "contact":
                    rows.append(describe(ctx, spec, info, footprint))

            def on_replan(ctx, replans=replans, boxed_at=boxed_at, info=info):
                costs, index = ctx["navigator"].last_costs()
                if not len(costs):
                    return False
                if boxed:  # every replan: (t, None, nan) where not boxed in
                    kind = boxed_kind(ctx, info) or (None, math.nan)
                    boxed_at.append((ctx["navigator"].status.elapsed, *kind))
                state = ctx["sim"].state()
                replans.append((round(ctx["navigator"].status.elapsed, 1),
                                round(ctx["sim"].rigid_clearance(state.x, state.y), 2),
                                int((costs[:, 5] == 0).sum()), int(costs[:, 5].min()),
                                int(costs[index, 5]), int(costs[:, 6].sum()),
                                ctx["navigator"].status.message[:60]))  # fmt: skip

            record = run_episode(spec, on_event=on_event,
                                 on_replan=on_replan if history or boxed else None)  # fmt: skip
            if boxed:
                hits = [r["t"] for r in rows if r["mapped"]]
                outcome = "succeeded" if record["success"] else "failed"
                summary.setdefault("_boxed", []).append((outcome, boxed_at, hits))
            first = next((r for r in rows if r["mapped"]), None)
            summary["episodes"] += 1
            summary["succeeded"] += record["success"]
            if first:
                summary["with_mapped_collision"] += 1
                summary["first_causes"][first_cause(first)] += 1
            if history and first:
                print("  replans (t, centre clearance, clear, least, chosen lethal, admissible, "
                      "status) up to the first mapped contact at", first["t"])  # fmt: skip
                for line in replans:
                    if line[0] <= first["t"]:
                        print("   ", *line)
            for row in rows:
                row["outcome"] = record["failure"] or "succeeded"
                out.write(json.dumps(row) + "\n")
            out.flush()
            print(spec.world, spec.layout, spec.seed, record["outcome"], len(rows), "contacts",
                  sum(r["mapped"] for r in rows), "mapped",
                  f"({first_cause(first)})" if first else "", flush=True)  # fmt: skip
    summary["first_causes"] = dict(summary["first_causes"].most_common())
    if boxed:
        summary["boxed"] = boxed_summary(summary.pop("_boxed", []))
    return summary


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    # the shipped HIP (contact_study.json; contact_study_boxed.json measured campaign v3's)
    parser.add_argument("--condition", default="hip")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--worlds", nargs="+", default=["in_distribution", "out_of_distribution"])
    parser.add_argument("--out", default="/tmp/contacts", help="one <out>_<world>.jsonl a world")
    parser.add_argument("--summary", default=None, help="e.g. bench/results/contact_study.json")
    parser.add_argument(
        "--history",
        action="store_true",
        help="print every replan before an episode's first mapped contact",
    )
    parser.add_argument(
        "--boxed", action="store_true", help="class every boxed-in replan (module docstring)"
    )
    args = parser.parse_args()
    # One process a world (the machine's cores), each its own episodes in order.
    with multiprocessing.get_context("spawn").Pool(len(args.worlds)) as pool:
        jobs = {w: pool.apply_async(run_world, (w, args.condition, args.episodes, args.history,
                                                f"{args.out}_{w}.jsonl", args.boxed))
                for w in args.worlds}  # fmt: skip
        worlds = {w: job.get() for w, job in jobs.items()}
    command = " ".join(["tools/run.sh python bench/contact_study.py", *sys.argv[1:]])
    result = {"what": "the first mapped collision of each episode, by what it came from "
                      "(bench/contact_study.py)",
              "condition": args.condition, "layouts": "50-59 (development)",
              "worlds": worlds, "commit": measured_at(),
              "command": command}  # fmt: skip
    report(result, args.summary)


if __name__ == "__main__":
    main()
