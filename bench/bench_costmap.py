#!/usr/bin/env python3
"""make bench-costmap: one costmap update against OctoMap's plain insertion.

Writes bench/results/costmap.json. A drive on the sparse in-distribution world
(layout 0; the figures the costmap's targets were set on) records the simulator's
default LiDAR scans; both maps take the same scans in the same order, with
hip_bringup/config/hip_costmap.yaml's parameters. `dense` holds the same for a drive
on the dense in-distribution world (development layout 50), where the campaign
spends its time (more grass returns per scan):

- update_ms: hip_costmap's full update per scan (insert, project to the 2D
  grid, inflate, normalise), median over the drive.
- octomap_plain_ms: octomap's plain insertPointCloud of the same scan at the
  same resolution and range (what octomap_server does), median, same run.
- grid_agreement: the share of 2D cells on which our obstacle layer equals the
  one the same projection rule gives for the plain octree, after the drive;
  obstacle_iou: the same comparison restricted to cells either calls an obstacle.
- (dense only) update_grid_ms and update_grid_with_grass_classifier_ms: the grid update
  alone on two maps given the same scans, without and with the grass classifier
  (models/grass_cells.txt, cells within 8 m), medians, and their ratio.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import numpy as np
from timing import measured_at

import hip_costmap

ROOT = Path(__file__).resolve().parents[1]
DENSE = ROOT / "catkin_ws" / "src" / "hip_bringup" / "worlds" / "in_distribution.yaml"


def measure(params: dict, scans: list) -> dict:
    ours = hip_costmap.TraversabilityMap(params)
    plain = hip_costmap.PlainOcTree(params)
    ours_ms, plain_ms = [], []
    for points, origin, pose in scans:
        start = time.perf_counter()
        ours.insert_scan(points, origin, pose)
        ours.update_grid()
        ours_ms.append(1e3 * (time.perf_counter() - start))
        start = time.perf_counter()
        plain.insert_point_cloud(points, origin, params["max_range"])
        plain_ms.append(1e3 * (time.perf_counter() - start))
    mine = ours.obstacles().astype(bool)
    theirs = hip_costmap.obstacles_of(ours, plain).astype(bool)
    union = mine | theirs
    return {
        "update_ms": round(float(np.median(ours_ms)), 3),
        "octomap_plain_ms": round(float(np.median(plain_ms)), 3),
        "speedup_vs_octomap": round(float(np.median(plain_ms) / np.median(ours_ms)), 1),
        "grid_agreement": round(float((mine == theirs).mean()), 4),
        "obstacle_iou": round(float((mine & theirs).sum() / max(union.sum(), 1)), 3),
        "scans": len(scans),
        "points_per_scan": int(np.median([len(p) for p, _, _ in scans])),
    }


def grass_classifier_cost(params: dict, scans: list) -> dict:
    """update_grid alone with and without the grass classifier (models/grass_cells.txt),
    on maps that took the same scans: median ms each and their ratio, same run."""
    plain = hip_costmap.TraversabilityMap(params)
    classified = hip_costmap.TraversabilityMap(params)
    classified.set_grass_classifier(
        hip_costmap.GrassClassifier(str(ROOT / "models" / "grass_cells.txt"))
    )
    plain_ms, classified_ms, freed = [], [], []
    for points, origin, pose in scans:
        for m, times in ((plain, plain_ms), (classified, classified_ms)):
            m.insert_scan(points, origin, pose)
            start = time.perf_counter()
            m.update_grid()
            times.append(1e3 * (time.perf_counter() - start))
        freed.append(int(classified.passable().sum()))
    return {
        "update_grid_ms": round(float(np.median(plain_ms)), 3),
        "update_grid_with_grass_classifier_ms": round(float(np.median(classified_ms)), 3),
        "grass_classifier_ratio": round(float(np.median(classified_ms) / np.median(plain_ms)), 2),
        "cells_freed_median": int(np.median(freed)),
    }


def main() -> None:
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    import costmap_band_sweep as sweep

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "costmap.json")
    args = parser.parse_args()
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    params = sweep.load_params(sweep.CONFIG / "hip_costmap.yaml")
    dense = sweep.record(layout=50, seed=1, seconds=args.seconds, world=DENSE)[1]
    result = {
        **measure(params, sweep.record(layout=0, seed=1, seconds=args.seconds)[1]),
        "targets": {
            "update_ms": "<= 10",
            "speedup_vs_octomap": ">= 10",
            "grid_agreement": ">= 0.98",
        },
        "dense": {**measure(params, dense), **grass_classifier_cost(params, dense)},
        "params": params,
        "cores_used": 1,
        "commit": measured_at(),
        "command": "make bench-costmap",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    keys = ("update_ms", "octomap_plain_ms", "speedup_vs_octomap", "grid_agreement")
    print(
        json.dumps({k: result[k] for k in keys}), json.dumps({k: result["dense"][k] for k in keys})
    )


if __name__ == "__main__":
    main()
