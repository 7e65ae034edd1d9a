#!/usr/bin/env python3
"""Can the LiDAR map alone tell tall grass from rigid parts, cell by cell? The study behind
the costmap's grass classifier (docs/PLANNER.md, "Telling grass from rigid parts").

    tools/run.sh python bench/grass_cells.py [--episodes 50] [--condition hip] [--range 8] \
        [--model models/grass_cells.txt] [--summary bench/results/grass_cells.json]

Drives `condition` on the development layouts (50-59 only) of each world and, at every
second replan, takes band obstacle cells within --range of the robot with the features the
costmap computes (TraversabilityMap.cell_features, cell_features.hpp), labelled by the
simulator's truth: rigid (a rigid part's footprint within a cell) or grass (a tuft's
within a cell and no rigid part within 0.3 m); other cells (slopes, canopies' shadows)
are left out.

Two things are scored on those cells. The simulator-labelled upper bound: the same trees
(hip_costmap.grass_model.fit) trained on the simulator's labels, cross-validated by
layout in distribution, what the map's shape allows. And `--model`, the shipped model
trained on labels the robot gathered itself on training layouts
(hip_eval.grass_labels), on every world. The figures: ROC AUC and, at the thresholds
that keep 99 % / 95 % of rigid cells lethal, at the model's own and at --threshold (the
costmap's, hip_costmap.yaml's grass_threshold, for the shipped model), the grass and rigid
cells freed and the share of (replan, rigid part) pairs that lose half their cells.
"""

from __future__ import annotations

import argparse
import multiprocessing
import sys

import numpy as np
from timing import measured_at, report

from hip_costmap import CELL_FEATURES
from hip_eval import campaign
from hip_eval.world_stats import footprint_distance
from hip_learner.frames import to_world_frame

RANGE = 8.0  # m: the grass model's range, by default (hip_eval.grass_labels.RANGE)
NEAR = 3.5  # m: the cells a 2 s trajectory and its footprint reach
PER_REPLAN = 300  # labelled cells kept a replan (seeded subsample)
WORLDS = ["in_distribution", "out_of_distribution", "in_distribution_autumn"]


def labels(info, centres_map, resolution, range_m=RANGE):
    """(label (M,): 1 rigid, 0 grass, -1 neither, part (M,): the nearest rigid part)."""
    rigid = [k for k, p in enumerate(info.primitives) if p.rigid]
    grass = [k for k, p in enumerate(info.primitives)
             if not info.classes[p.class_index].rigid]  # fmt: skip
    out = np.full(len(centres_map), -1, int)
    part = np.full(len(centres_map), -1, int)
    if not len(centres_map):
        return out, part
    centre = centres_map.mean(0)

    def near(ids):
        return [k for k in ids if np.hypot(*(info.primitives[k].base[:2] - centre)) < range_m + 4]

    rigid, grass = near(rigid), near(grass)
    d_rigid = (footprint_distance(centres_map, [info.primitives[k] for k in rigid])
               if rigid else np.full((1, len(centres_map)), np.inf))  # fmt: skip
    d_grass = (footprint_distance(centres_map, [info.primitives[k] for k in grass]).min(0)
               if grass else np.full(len(centres_map), np.inf))  # fmt: skip
    nearest = d_rigid.min(0)
    out[(d_grass <= resolution) & (nearest > 0.3)] = 0
    out[nearest <= resolution] = 1
    if rigid:
        part = np.asarray(rigid)[d_rigid.argmin(0)]
    part[out != 1] = -1
    return out, part


def collect(world: str, condition: str, episodes: int, range_m: float) -> dict:
    from hip_eval.episode import run_episode, simulator

    # Every development layout, episodes // 10 each.
    specs = campaign.episodes([world], [condition], episodes, first_layout=50,
                              per_layout=max(1, episodes // 10))  # fmt: skip
    assert all(50 <= s.layout <= 59 for s in specs), "development layouts only"
    rows = {"x": [], "y": [], "layout": [], "group": [], "part": []}
    for spec in specs:
        info = simulator(spec.world, spec.layout).world_info()
        rng = np.random.default_rng(spec.seed)
        count = [0]

        def on_replan(ctx, info=info, rng=rng, count=count, spec=spec):
            count[0] += 1
            if count[0] % 2:
                return False
            m = ctx["costmap"]
            cells, feats = m.cell_features(range_m)
            pick = np.sort(rng.choice(len(cells), min(len(cells), 2 * PER_REPLAN), replace=False))
            centres = np.asarray(m.origin)[:2] + m.resolution * (cells[pick] + 0.5)
            label, part = labels(info, to_world_frame(centres, ctx["map_from_odom"]), m.resolution,
                                 range_m)  # fmt: skip
            keep = np.nonzero(label >= 0)[0][:PER_REPLAN]
            rows["x"].append(feats[pick][keep])
            rows["y"].append(label[keep])
            rows["layout"].append(np.full(len(keep), spec.layout))
            rows["group"].append(np.full(len(keep), spec.seed * 10000 + count[0]))  # a replan
            rows["part"].append(part[keep])
            return False

        record = run_episode(spec, on_replan=on_replan)
        print(world, spec.layout, spec.seed, record["outcome"], count[0], "replans", flush=True)
    return {k: np.concatenate(v) for k, v in rows.items()}


def operating_points(y, p, group, part, threshold=None, operating=None) -> dict:
    """ROC AUC; at thresholds keeping 99 % / 95 % of rigid cells lethal (and at
    `threshold`, a model's own, and `operating`, the one a costmap uses): grass freed,
    rigid cells freed, and the share of
    (replan, rigid part) pairs that lose half their labelled cells or more."""
    from sklearn.metrics import roc_auc_score

    out = {"cells": int(len(y)), "grass_share": round(float((y == 0).mean()), 3),
           "auc": round(float(roc_auc_score(y, p)), 4)}  # fmt: skip
    rigid = y == 1
    points = {f"rigid_kept_{keep}": np.quantile(p[rigid], 1.0 - keep) for keep in (0.99, 0.95)}
    if threshold is not None:
        points["model_threshold"] = threshold
    if operating is not None:
        points["operating_threshold"] = operating
    for name, thr in points.items():
        freed = p < thr  # cells below are passable
        pairs = {}
        for g, k, f in zip(group[rigid], part[rigid], freed[rigid], strict=True):
            pairs.setdefault((g, k), []).append(f)
        lost = np.mean([np.mean(v) >= 0.5 for v in pairs.values()])
        out[name] = {"grass_freed": round(float(freed[~rigid].mean()), 3),
                     "rigid_freed": round(float(freed[rigid].mean()), 4),
                     "rigid_parts_half_freed": round(float(lost), 4)}  # fmt: skip
    return out


def study(data: dict, train_world: str, model_path: str | None,
          operating: float | None = None) -> dict:  # fmt: skip
    """The simulator-labelled upper bound (cross-validated by layout), and the shipped
    self-supervised model on every world's development cells."""
    from sklearn.model_selection import GroupKFold

    from hip_costmap.grass_model import fit

    d = data[train_world]
    x, y, layout = d["x"], d["y"], d["layout"]
    p = np.zeros(len(y))
    for train, test in GroupKFold(n_splits=5).split(x, y, layout):
        p[test] = fit(x[train], y[train]).predict_proba(x[test].astype(np.float64))[:, 1]
    result = {f"{train_world}, simulator labels (5-fold by layout)":
              operating_points(y, p, d["group"], d["part"])}  # fmt: skip
    near = x[:, CELL_FEATURES.index("range")] <= NEAR
    result[f"{train_world}, simulator labels, within {NEAR} m"] = operating_points(
        y[near], p[near], d["group"][near], d["part"][near])  # fmt: skip
    if model_path:
        from hip_costmap import GrassClassifier

        model = GrassClassifier(model_path)
        for world, w in data.items():
            q = model.rigid_probability(w["x"])
            result[f"{world}, {model_path}"] = operating_points(
                w["y"], q, w["group"], w["part"], model.threshold, operating)  # fmt: skip
            near = w["x"][:, CELL_FEATURES.index("range")] <= NEAR
            result[f"{world}, {model_path}, within {NEAR} m"] = operating_points(
                w["y"][near],
                q[near],
                w["group"][near],
                w["part"][near],
                model.threshold,
                operating,
            )
    return result


def shipped_threshold() -> float:
    """hip_costmap.yaml's grass_threshold: the shipped model's operating point."""
    from hip_eval.episode import grass_classifier

    return float(grass_classifier("").threshold)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--condition", default="hip")
    parser.add_argument("--episodes", type=int, default=50, help="per world")
    parser.add_argument("--worlds", nargs="+", default=WORLDS)
    parser.add_argument("--range", type=float, default=RANGE, help="m: cells collected")
    parser.add_argument("--model", default="models/grass_cells.txt", help="'' for none")
    parser.add_argument("--threshold", type=float, default=None,
                        help="P(rigid) the costmap uses (default: hip_costmap.yaml's "
                             "grass_threshold for the shipped model, else none)")  # fmt: skip
    parser.add_argument("--cache", default="/tmp/grass_cells.npz", help="collected cells")
    parser.add_argument("--reuse", action="store_true", help="study the cache, collect nothing")
    parser.add_argument("--summary", default=None, help="e.g. bench/results/grass_cells.json")
    args = parser.parse_args()
    operating = args.threshold
    if operating is None and args.model == "models/grass_cells.txt":
        operating = shipped_threshold()
    keys = ("x", "y", "layout", "group", "part")
    if args.reuse:
        z = np.load(args.cache)
        data = {w: {k: z[f"{w}/{k}"] for k in keys} for w in args.worlds}
        collected_at = str(z["commit"]) if "commit" in z else "unknown"
    else:
        with multiprocessing.get_context("spawn").Pool(2) as pool:
            jobs = {w: pool.apply_async(collect, (w, args.condition, args.episodes, args.range))
                    for w in args.worlds}  # fmt: skip
            data = {w: job.get() for w, job in jobs.items()}
        collected_at = measured_at()
        arrays = {f"{w}/{k}": d[k] for w, d in data.items() for k in keys}
        np.savez_compressed(args.cache, commit=collected_at, **arrays)
    result = {"what": "grass against rigid obstacle cells from the LiDAR map's shape "
                      "(bench/grass_cells.py)",
              "condition": args.condition, "layouts": "50-59 (development)",
              "episodes_per_world": args.episodes, "range": args.range,
              "features": list(CELL_FEATURES),
              "operating_threshold": operating,
              "results": study(data, args.worlds[0], args.model or None, operating),
              "cells_collected_at": collected_at, "commit": measured_at(),
              "command": " ".join(["tools/run.sh python bench/grass_cells.py",
                                   *sys.argv[1:]])}  # fmt: skip
    report(result, args.summary)


if __name__ == "__main__":
    main()
