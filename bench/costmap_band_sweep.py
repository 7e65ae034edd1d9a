#!/usr/bin/env python3
"""The costmap's dilemma, measured: which cells each LiDAR height band flags.

Drives the simulated Husky on held-out in-distribution layouts, records its
LiDAR scans, replays them into hip_costmap with a sweep of `band_min` and
compares each obstacle layer with the simulator's ground truth, object by
object: the share of rigid objects (tree trunks, bushes, rocks) with a flagged
cell on their footprint, and the share of tall-grass tufts flagged (grass is
passable). Objects count when the drive came within 12 m and at least 30% of
their footprint was observed. Writes
bench/results/costmap_band_sweep.json; `make costmap-sweep` runs it.

The default band of hip_bringup/config/hip_costmap.yaml is the one with the
best balanced accuracy, 1/2 * (rigid objects flagged + grass tufts passed).
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

import numpy as np
from timing import measured_at

import hip_costmap
import husky_sim

ROOT = Path(__file__).resolve().parents[1]
WORLD = ROOT / "catkin_ws" / "src" / "hip_bringup" / "worlds" / "in_distribution_sparse.yaml"
CONFIG = ROOT / "catkin_ws" / "src" / "hip_bringup" / "config"


def load_params(path: Path) -> dict:
    import yaml

    return {
        k: float(v)
        for k, v in yaml.safe_load(path.read_text()).items()
        if k in hip_costmap.param_names()
    }


def record(layout: int, seed: int, seconds: float, world: Path = WORLD):
    """Scans (points in the world frame, sensor origin, robot pose) of one drive."""
    sim = husky_sim.Simulator(str(world), layout)
    sim.reset(seed)
    rng = np.random.default_rng(seed)
    scans, v, w = [], 0.8, 0.0
    for k in range(int(seconds / sim.frame_dt)):
        if k % 45 == 0:  # sticky random turns, 1.5 s each
            w = rng.uniform(-0.8, 0.8)
        frame = sim.step(v, w)
        if any(e.type != "contact" for e in frame.events):
            sim.reset(int(rng.integers(1 << 30)))
        if frame.lidar_due:
            points, _, _ = sim.lidar()
            pose = sim.lidar_pose()
            world = (points @ pose[:3, :3].T + pose[:3, 3]).astype(np.float32)
            scans.append((world, pose[:3, 3].copy(), sim.state().pose))
    return sim, scans


def objects_seen(sim: husky_sim.Simulator, path: np.ndarray, reach: float) -> list[dict]:
    """Ground-truth footprints the drive came within `reach` of (canopies excluded)."""
    info = sim.world_info()
    out = []
    for prim in info.primitives:
        cls = info.classes[prim.class_index]
        if cls.rigid and not prim.rigid:
            continue  # canopies: overhead, not obstacles
        x, y = prim.base[:2]
        if np.min(np.hypot(path[:, 0] - x, path[:, 1] - y)) > reach:
            continue
        r = prim.radius if prim.shape != "box" else 0.5 * np.hypot(prim.length, prim.width)
        out.append({"class": cls.name, "x": x, "y": y, "r": r})
    return out


def flagged_share(flagged: np.ndarray, seen: np.ndarray, origin, res: float, obj: dict):
    """Whether any seen cell of the footprint (grown by a cell) is flagged; None if unseen."""
    n = flagged.shape[0]
    r = obj["r"] + res
    i0, i1 = int((obj["x"] - r - origin[0]) / res), int((obj["x"] + r - origin[0]) / res) + 1
    j0, j1 = int((obj["y"] - r - origin[1]) / res), int((obj["y"] + r - origin[1]) / res) + 1
    if i0 < 0 or j0 < 0 or i1 > n or j1 > n:
        return None
    xs = origin[0] + res * (np.arange(i0, i1) + 0.5)
    ys = origin[1] + res * (np.arange(j0, j1) + 0.5)
    gx, gy = np.meshgrid(xs, ys)
    inside = (gx - obj["x"]) ** 2 + (gy - obj["y"]) ** 2 <= r**2
    seen_here = seen[j0:j1, i0:i1] & inside
    if seen_here.sum() < 0.3 * inside.sum():
        return None
    return bool((flagged[j0:j1, i0:i1] & inside).any())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--layouts", type=int, nargs="+", default=[900, 901, 902])
    parser.add_argument("--seconds", type=float, default=25.0)
    parser.add_argument(
        "--band-min", type=float, nargs="+", default=[0.15, 0.25, 0.4, 0.55, 0.7, 0.85, 1.0]
    )
    parser.add_argument(
        "--out", type=Path, default=ROOT / "bench" / "results" / "costmap_band_sweep.json"
    )
    args = parser.parse_args()
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    base = load_params(CONFIG / "hip_costmap.yaml")
    drives = [record(layout, layout, args.seconds) for layout in args.layouts]
    rows = []
    for band_min in args.band_min:
        totals: dict[str, list[int]] = {}
        for sim, scans in drives:
            params = dict(base, band_min=band_min)
            costmap = hip_costmap.TraversabilityMap(params)
            for points, origin, pose in scans:
                costmap.insert_scan(points, origin, pose)
            costmap.update_grid()
            flagged = costmap.obstacles().astype(bool)
            seen = costmap.raw() != 255
            path = np.array([pose[:2, 3] for _, _, pose in scans])
            for obj in objects_seen(sim, path, reach=12.0):
                hit = flagged_share(flagged, seen, costmap.origin, costmap.resolution, obj)
                if hit is None:
                    continue
                t = totals.setdefault(obj["class"], [0, 0])
                t[0] += hit
                t[1] += 1
        row = {"band_min": band_min, "band_max": base["band_max"]}
        for name, (hit, total) in sorted(totals.items()):
            row[f"{name}_flagged"] = round(hit / max(total, 1), 3)
            row[f"{name}_seen"] = total
        rigid = [totals[n] for n in totals if n != "tall_grass"]
        row["rigid_flagged"] = round(sum(h for h, _ in rigid) / max(sum(t for _, t in rigid), 1), 3)
        row["balanced_accuracy"] = round(
            0.5 * (row["rigid_flagged"] + 1 - row.get("tall_grass_flagged", 0.0)), 3
        )
        rows.append(row)
        print(json.dumps(row))
    best = max(rows, key=lambda r: r["balanced_accuracy"])
    result = {
        "rows": rows,
        "best_band_min": best["band_min"],
        "layouts": args.layouts,
        "seconds_per_drive": args.seconds,
        "commit": measured_at(),
        "command": "make costmap-sweep",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"best balanced accuracy at band_min = {best['band_min']}")


if __name__ == "__main__":
    main()
