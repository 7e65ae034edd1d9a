#!/usr/bin/env python3
"""Can the LiDAR map alone tell tall grass from rigid parts, cell by cell? A study for a
grass classifier in the costmap (docs/PLANNER.md, "Where the missing goals are").

    tools/run.sh python bench/grass_cells.py [--episodes 40] [--condition hip] \
        [--summary bench/results/grass_cells.json]

Drives `condition` on the development layouts (50-59 only) of each world and, at every
second replan, describes obstacle cells within RANGE of the robot by what the robot's own
map holds (features below), labelled by the simulator's truth: rigid (a rigid part's
footprint within a cell) or grass (a tuft's within a cell and no rigid part within
0.3 m); other cells (slopes, canopies' shadows) are left out. A gradient-boosted
classifier (scikit-learn) is scored by layout-grouped cross-validation in distribution,
and trained on every in-distribution cell and tested on the other worlds.

The labels here are the simulator's, so this measures what the map's geometry allows, an
upper bound for a self-supervised classifier trained on the same features. The figures:
ROC AUC, the share of grass cells freed while 99 % / 95 % of rigid cells stay lethal,
and the share of rigid parts seen at a replan that would lose half their cells or more.

Features of a cell (ground = the lowest occupied voxel within 0.3 m, as the costmap's):
its top above the ground, its occupied voxels in the band (0.15-1.2 m), its voxels there
that were hit once and missed since (log-odds below the threshold: rays passed through),
their mean log-odds; the share of obstacle cells, the mean top and the pass-through
share in 3 x 3, 5 x 5, 9 x 9 and 13 x 13 windows; the top's spread over 5 x 5; the area
and extent of its 8-connected blob of obstacle cells; its range from the robot.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import sys

import numpy as np
from scipy import ndimage
from timing import measured_at

from hip_eval import campaign
from hip_eval.world_stats import footprint_distance
from hip_learner.frames import to_world_frame

RANGE = 3.5  # m: the cells a 2 s trajectory and its footprint reach
HALF = 45  # cells: the patch around the robot (4.5 m at 0.1 m)
PER_REPLAN = 300  # labelled cells kept a replan (seeded subsample)
BAND = (0.15, 1.2)  # m above the ground: hip_costmap.yaml's band
WINDOWS = (3, 5, 9, 13)
FEATURES = (
    ["top", "occupied", "passed", "log_odds"]
    + [f"{name}_{w}" for w in WINDOWS for name in ("fill", "mean_top", "pass_share")]
    + ["top_spread_5", "blob_area", "blob_extent", "range"]
)


def cell_features(obstacles, origin, resolution, voxels, robot_xy):
    """(cells (M, 2) odom centres, features (M, len(FEATURES))) of the obstacle cells
    within RANGE of robot_xy (odom)."""
    n = obstacles.shape[0]
    ci, cj = np.floor((np.asarray(robot_xy) - origin) / resolution).astype(int)
    lo_i, lo_j = max(ci - HALF, 0), max(cj - HALF, 0)
    hi_i, hi_j = min(ci + HALF + 1, n), min(cj + HALF + 1, n)
    obs = obstacles[lo_j:hi_j, lo_i:hi_i].astype(bool)
    h, w = obs.shape
    v = voxels
    vi = np.floor((v[:, 0] - origin[0]) / resolution).astype(int) - lo_i
    vj = np.floor((v[:, 1] - origin[1]) / resolution).astype(int) - lo_j
    inside = (vi >= 0) & (vj >= 0) & (vi < w) & (vj < h)
    v, vi, vj = v[inside], vi[inside], vj[inside]
    occupied = v[:, 3] >= 0.0
    flat = vj * w + vi
    lowest = np.full(h * w, np.inf)
    np.minimum.at(lowest, flat[occupied], v[occupied, 2])
    ground = ndimage.minimum_filter(lowest.reshape(h, w), size=7, mode="nearest").ravel()
    above = v[:, 2] - ground[flat]
    band = (above >= BAND[0]) & (above <= BAND[1])
    occ_band, pass_band = band & occupied, band & ~occupied
    top = np.zeros(h * w)
    np.maximum.at(top, flat[occ_band], above[occ_band])
    n_occ = np.bincount(flat[occ_band], minlength=h * w).astype(float)
    n_pass = np.bincount(flat[pass_band], minlength=h * w).astype(float)
    lo_sum = np.bincount(flat[occ_band], weights=v[occ_band, 3], minlength=h * w)
    mean_lo = np.where(n_occ > 0, lo_sum / np.maximum(n_occ, 1), 0.0)
    top2, occ2, pass2 = (a.reshape(h, w) for a in (top, n_occ, n_pass))
    columns = [top2, occ2, pass2, mean_lo.reshape(h, w)]
    fobs = obs.astype(float)
    for size in WINDOWS:
        fill = ndimage.uniform_filter(fobs, size, mode="constant")
        top_sum = ndimage.uniform_filter(top2 * fobs, size, mode="constant")
        occ_w = ndimage.uniform_filter(occ2, size, mode="constant")
        pass_w = ndimage.uniform_filter(pass2, size, mode="constant")
        columns += [
            fill,
            top_sum / np.maximum(fill, 1e-6),
            pass_w / np.maximum(occ_w + pass_w, 1e-6),
        ]
    m1 = ndimage.uniform_filter(top2, 5, mode="constant")
    m2 = ndimage.uniform_filter(top2 * top2, 5, mode="constant")
    columns.append(np.sqrt(np.maximum(m2 - m1 * m1, 0.0)))
    blobs, count = ndimage.label(obs, structure=np.ones((3, 3)))
    area = np.bincount(blobs.ravel(), minlength=count + 1).astype(float)
    area[0] = 0.0
    extent = np.zeros(count + 1)
    for k, sl in enumerate(ndimage.find_objects(blobs), start=1):
        if sl is not None:
            extent[k] = max(sl[0].stop - sl[0].start, sl[1].stop - sl[1].start)
    columns += [area[blobs], extent[blobs]]
    rows, cols = np.nonzero(obs)
    centres = origin + resolution * (np.stack([cols + lo_i, rows + lo_j], 1) + 0.5)
    dist = np.linalg.norm(centres - np.asarray(robot_xy), axis=1)
    keep = dist <= RANGE
    rows, cols, centres, dist = rows[keep], cols[keep], centres[keep], dist[keep]
    feats = np.stack([c[rows, cols] for c in columns] + [dist], 1)
    return centres, feats


def labels(info, centres_map, resolution):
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
        return [k for k in ids if np.hypot(*(info.primitives[k].base[:2] - centre)) < RANGE + 4]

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


def collect(world: str, condition: str, episodes: int) -> dict:
    from hip_eval.episode import run_episode, simulator

    specs = campaign.episodes([world], [condition], episodes, first_layout=50)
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
            origin, res = np.asarray(m.origin)[:2], m.resolution
            centres, feats = cell_features(
                m.obstacles(), origin, res, m.voxel_log_odds(), ctx["pose"][:2]
            )
            label, part = labels(info, to_world_frame(centres, ctx["map_from_odom"]), res)
            keep = np.nonzero(label >= 0)[0]
            if len(keep) > PER_REPLAN:
                keep = np.sort(rng.choice(keep, PER_REPLAN, replace=False))
            rows["x"].append(feats[keep])
            rows["y"].append(label[keep])
            rows["layout"].append(np.full(len(keep), spec.layout))
            group = spec.seed * 10000 + count[0]  # one replan
            rows["group"].append(np.full(len(keep), group))
            rows["part"].append(part[keep])
            return False

        record = run_episode(spec, on_replan=on_replan)
        print(world, spec.layout, spec.seed, record["outcome"], count[0], "replans", flush=True)
    return {k: np.concatenate(v) for k, v in rows.items()}


def operating_points(y, p, group, part) -> dict:
    """At thresholds keeping 99 % / 95 % of rigid cells lethal: grass freed, and the share
    of (replan, rigid part) pairs that lose half their labelled cells or more."""
    out = {"cells": int(len(y)), "grass_share": round(float((y == 0).mean()), 3)}
    from sklearn.metrics import roc_auc_score

    out["auc"] = round(float(roc_auc_score(y, p)), 4)
    rigid = y == 1
    for keep in (0.99, 0.95):
        thr = np.quantile(p[rigid], 1.0 - keep)  # cells below are freed
        freed = p < thr
        pairs = {}
        for g, k, f in zip(group[rigid], part[rigid], freed[rigid]):
            pairs.setdefault((g, k), []).append(f)
        lost = np.mean([np.mean(v) >= 0.5 for v in pairs.values()])
        out[f"grass_freed_at_rigid_kept_{keep}"] = round(float(freed[~rigid].mean()), 3)
        out[f"rigid_parts_half_freed_at_{keep}"] = round(float(lost), 4)
    return out


def study(data: dict, train_world: str) -> dict:
    from sklearn.ensemble import HistGradientBoostingClassifier
    from sklearn.linear_model import LogisticRegression
    from sklearn.model_selection import GroupKFold
    from sklearn.pipeline import make_pipeline
    from sklearn.preprocessing import StandardScaler

    def model():
        return HistGradientBoostingClassifier(max_iter=200, learning_rate=0.1, random_state=0)

    def linear():
        return make_pipeline(StandardScaler(), LogisticRegression(max_iter=2000))

    d = data[train_world]
    x, y, layout = d["x"], d["y"], d["layout"]
    p = np.zeros(len(y))
    for train, test in GroupKFold(n_splits=5).split(x, y, layout):
        p[test] = model().fit(x[train], y[train]).predict_proba(x[test])[:, 1]
    result = {
        f"{train_world} (5-fold, grouped by layout)": operating_points(y, p, d["group"], d["part"])
    }
    # The obstacle grid alone (no voxels: what the 2D layer gives), and a linear model on
    # every feature (what ports to the costmap's C++ as a weight vector).
    grid_only = [k for k, f in enumerate(FEATURES)
                 if f.startswith(("fill", "blob")) or f == "range"]  # fmt: skip
    for name, cols, make in (("grid features only", grid_only, model),
                             ("logistic regression", list(range(len(FEATURES))), linear)):  # fmt: skip
        q = np.zeros(len(y))
        for train, test in GroupKFold(n_splits=5).split(x, y, layout):
            q[test] = make().fit(x[train][:, cols], y[train]).predict_proba(x[test][:, cols])[:, 1]
        result[f"{train_world} (5-fold), {name}"] = operating_points(y, q, d["group"], d["part"])
    # One feature alone, for scale: the obstacle share of the 9 x 9 window (higher: rigid).
    fill = x[:, FEATURES.index("fill_9")]
    result[f"{train_world}, fill_9 alone"] = operating_points(y, fill, d["group"], d["part"])
    final = model().fit(x, y)
    for world, other in data.items():
        if world != train_world:
            q = final.predict_proba(other["x"])[:, 1]
            result[f"{world} (trained on {train_world})"] = operating_points(
                other["y"], q, other["group"], other["part"])  # fmt: skip
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--condition", default="hip")
    parser.add_argument("--episodes", type=int, default=40, help="per world")
    parser.add_argument("--worlds", nargs="+",
                        default=["in_distribution", "out_of_distribution", "in_distribution_autumn"])  # fmt: skip
    parser.add_argument("--cache", default="/tmp/grass_cells.npz", help="collected cells")
    parser.add_argument("--reuse", action="store_true", help="study the cache, collect nothing")
    parser.add_argument("--summary", default=None, help="e.g. bench/results/grass_cells.json")
    args = parser.parse_args()
    if args.reuse:
        z = np.load(args.cache)
        data = {w: {k: z[f"{w}/{k}"] for k in ("x", "y", "layout", "group", "part")}
                for w in args.worlds}  # fmt: skip
    else:
        with multiprocessing.get_context("spawn").Pool(2) as pool:
            jobs = {w: pool.apply_async(collect, (w, args.condition, args.episodes))
                    for w in args.worlds}  # fmt: skip
            data = {w: job.get() for w, job in jobs.items()}
        np.savez_compressed(
            args.cache, **{f"{w}/{k}": v for w, d in data.items() for k, v in d.items()}
        )
    result = {"what": "grass against rigid cells from the LiDAR map's geometry, with the "
                      "simulator's labels (bench/grass_cells.py)",
              "condition": args.condition, "layouts": "50-59 (development)",
              "episodes_per_world": args.episodes, "features": list(FEATURES),
              "results": study(data, args.worlds[0]), "commit": measured_at(),
              "command": " ".join(["tools/run.sh python bench/grass_cells.py", *sys.argv[1:]])}  # fmt: skip
    print(json.dumps(result, indent=1))
    if args.summary:
        with open(args.summary, "w") as f:
            json.dump(result, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
