"""Labels for the costmap's grass classifier, gathered by the robot itself, and its
training (hip_costmap.grass_model).

    python -m hip_eval.grass_labels collect --out /tmp/grass_labels [--episodes 100] [--range 8]
    python -m hip_eval.grass_labels train /tmp/grass_labels --out models/grass_cells.txt

`collect` drives each condition (Random and HIP by default) on the training layouts of
the in-distribution world (0-9: the learner's; never development or evaluation ones)
with the costmap built, and at every replan keeps the features of the band's obstacle
cells within --range (RANGE by default; TraversabilityMap.cell_features). After the
episode each kept cell is labelled from what the robot met, not from the simulator's
object list:

- passable (0): the robot's body later or earlier covered the cell (its odometry path,
  BODY_INSIDE of the body) with no contact within CONTACT_QUIET seconds: it drove through;
- rigid (1): the cell lay within CONTACT_RING ahead of the body at a contact (a bump;
  behind it reversing, all round it standing) and the robot never drove through it;
- the rest stay unlabelled and are dropped.

One file an episode (resumable: a file that is there is not run again). `train` fits the
trees on every labelled cell, picks the threshold that keeps `rigid_kept` of the rigid
training cells lethal, and writes the model with a card beside it.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

RANGE = 8.0  # m: the cells classified around the robot, by default (the model file's range)
PER_REPLAN = 400  # labelled cells kept a replan at most (seeded subsample)
BODY_INSIDE = (0.85, 0.75)  # m: a cell under this much of the 0.99 x 0.90 m body is driven over
BODY = (0.99, 0.90)  # m: husky_sim's collision body
CONTACT_RING = 0.25  # m outside the body at a contact
CONTACT_QUIET = 1.0  # s
TRAINING_LAYOUTS = range(0, 10)


def _cell_keys(xy: np.ndarray, resolution: float) -> np.ndarray:
    """int64 keys of the grid cells holding the (N, 2) odom points."""
    ij = np.floor(np.asarray(xy) / resolution).astype(np.int64)
    return ij[:, 0] * 1_000_003 + ij[:, 1]


def _rectangle(x: float, y: float, yaw: float, size, step: float, grow: float = 0.0):
    along = np.arange(-size[0] / 2 - grow, size[0] / 2 + grow + 1e-9, step)
    across = np.arange(-size[1] / 2 - grow, size[1] / 2 + grow + 1e-9, step)
    a, b = (g.ravel() for g in np.meshgrid(along, across))
    c, s = math.cos(yaw), math.sin(yaw)
    return np.stack([x + a * c - b * s, y + a * s + b * c], 1), a, b


def driven_over(path: np.ndarray, times: np.ndarray, contacts: list[float], resolution: float):
    """Keys of the cells the body covered (BODY_INSIDE) at path steps with no contact
    within CONTACT_QUIET s; path (N, 2) odom points, heading from the motion."""
    keys = set()
    heading = 0.0
    contact_t = np.asarray(contacts, dtype=float)
    for k in range(len(path)):
        if k > 0 and np.linalg.norm(path[k] - path[k - 1]) > 0.01:
            heading = math.atan2(*(path[k] - path[k - 1])[::-1])
        if len(contact_t) and np.min(np.abs(contact_t - times[k])) < CONTACT_QUIET:
            continue
        points, _, _ = _rectangle(*path[k], heading, BODY_INSIDE, resolution / 2)
        keys.update(_cell_keys(points, resolution).tolist())
    return keys


def bumped(poses: list[tuple], resolution: float) -> dict[int, int]:
    """{key: contact} of the cells within CONTACT_RING outside the body at each contact
    pose (x, y, yaw, direction): ahead of its front where it was driving forward
    (direction 1), behind its back reversing (-1), all round where it was not moving (0).
    A cell in the rings of several contacts belongs to the first (its index in poses)."""
    keys: dict[int, int] = {}
    for contact, (x, y, yaw, direction) in enumerate(poses):
        points, a, b = _rectangle(x, y, yaw, BODY, resolution / 2, grow=CONTACT_RING)
        if direction:
            outside = direction * a > BODY[0] / 2
        else:
            outside = (np.abs(a) > BODY[0] / 2) | (np.abs(b) > BODY[1] / 2)
        for key in _cell_keys(points[outside], resolution).tolist():
            keys.setdefault(key, contact)
    return keys


def contact_directions(path: np.ndarray, times: np.ndarray, contacts: list[tuple]) -> list:
    """(x, y, yaw, direction) of each contact (time, x, y, yaw): the sign of the body's
    forward motion over the CONTACT_QUIET / 2 s before it along the odometry path (0
    where it moved less than 5 cm)."""
    out = []
    for t, x, y, yaw in contacts:
        k = int(np.clip(np.searchsorted(times, t), 0, len(path) - 1))
        j = int(np.clip(np.searchsorted(times, t - CONTACT_QUIET / 2), 0, len(path) - 1))
        forward = float(np.dot(path[k] - path[j], [math.cos(yaw), math.sin(yaw)]))
        out.append((x, y, yaw, 0 if abs(forward) < 0.05 else int(np.sign(forward))))
    return out


def collect_episode(spec, range_m: float = RANGE) -> dict:
    """The labelled cells within range_m of one episode: x (M, F) features, y (M,)
    labels, and the episode's record."""
    from hip_eval.episode import FRAMES_PER_CONTROL, run_episode
    from hip_learner.frames import to_robot_frame

    rng = np.random.default_rng(spec.seed)
    seen = []  # (keys, features) a replan
    contacts, contact_poses = [], []
    frame = {}

    def on_replan(ctx):
        m = ctx["costmap"]
        frame.setdefault("map_from_odom", ctx["map_from_odom"])
        frame["resolution"] = m.resolution
        cells, features = m.cell_features(range_m)
        centres = np.asarray(m.origin)[:2] + m.resolution * (cells + 0.5)
        seen.append((_cell_keys(centres, m.resolution), features))
        return False

    def on_event(ctx):
        if ctx["event"].type == "contact":
            odom = ctx["sim"].odometry()
            contacts.append(ctx["sim"].time)
            contact_poses.append((ctx["sim"].time, odom.x, odom.y, odom.yaw))

    record = run_episode(spec, on_replan=on_replan, on_event=on_event, trace=True)
    out = {"x": np.zeros((0, 20), np.float32), "y": np.zeros(0, np.int8),
           "group": np.zeros(0, np.int32), "key": np.zeros(0, np.int64)}  # fmt: skip
    if not seen:
        return {**out, "record": record}
    resolution = frame["resolution"]
    # The path in the odom frame: the worlds' odometry is exact, so the trace (true map
    # frame) through the episode's fixed map -> odom is what the robot's odometry read.
    path = to_robot_frame(np.asarray(record["trace"], float), frame["map_from_odom"])
    dt = FRAMES_PER_CONTROL / 30.0
    times = dt * np.arange(len(path))
    passable = driven_over(path, times, contacts, resolution)
    ring = bumped(contact_directions(path, times, contact_poses), resolution)
    rigid = {k: c for k, c in ring.items() if k not in passable}
    xs, ys, groups, cells = [], [], [], []
    for keys, features in seen:
        y = np.full(len(keys), -1, np.int8)
        y[np.isin(keys, list(passable))] = 0
        y[np.isin(keys, list(rigid))] = 1
        keep = np.nonzero(y >= 0)[0]
        if len(keep) > PER_REPLAN:
            keep = np.sort(rng.choice(keep, PER_REPLAN, replace=False))
        xs.append(features[keep])
        ys.append(y[keep])
        groups.append(np.array([rigid.get(int(k), -1) for k in keys[keep]], np.int32))
        cells.append(keys[keep])
    return {"x": np.concatenate(xs), "y": np.concatenate(ys), "group": np.concatenate(groups),
            "key": np.concatenate(cells), "record": record}  # fmt: skip


def collect(out: Path, conditions: list[str], episodes: int, workers: int = 2,
            range_m: float = RANGE) -> None:  # fmt: skip
    """collect_episode for `episodes` episodes a condition on TRAINING_LAYOUTS, one .npz
    an episode in `out` (an existing one is kept: resumable; one of another range is
    refused)."""
    import multiprocessing

    from hip_eval import campaign

    per_layout = max(1, episodes // len(TRAINING_LAYOUTS))
    specs = campaign.episodes(["in_distribution"], conditions, episodes, first_seed=0,
                              first_layout=0, per_layout=per_layout)  # fmt: skip
    assert all(s.layout in TRAINING_LAYOUTS for s in specs), "training layouts only"
    out.mkdir(parents=True, exist_ok=True)
    _check_range(out, range_m)
    todo = [s for s in specs if not _episode_file(out, s).exists()]
    print(f"{len(specs) - len(todo)} of {len(specs)} episodes already in {out}", flush=True)
    with multiprocessing.get_context("spawn").Pool(workers) as pool:
        for k, (spec, counts) in enumerate(
            pool.imap(_collect_one, [(out, s, range_m) for s in todo])
        ):
            print(f"[{k + 1}/{len(todo)}] {spec.method} layout {spec.layout} seed {spec.seed}: "
                  f"{counts}", flush=True)  # fmt: skip


def _episode_file(out: Path, spec) -> Path:
    return out / f"{spec.method}_{spec.layout:03d}_{spec.seed:05d}.npz"


def _check_range(out: Path, range_m: float) -> None:
    """A folder holds cells of one range: its `range` file says which."""
    marker = out / "range"
    if marker.exists() and float(marker.read_text()) != range_m:
        raise ValueError(f"{out} holds cells within {marker.read_text().strip()} m, "
                         f"not {range_m} m: collect into another folder")  # fmt: skip
    marker.write_text(f"{range_m!r}\n")


def folder_range(folder: Path) -> float:
    """The range a folder's cells were collected within (RANGE before it said)."""
    marker = folder / "range"
    return float(marker.read_text()) if marker.exists() else RANGE


def _collect_one(args):
    out, spec, range_m = args
    cells = collect_episode(spec, range_m)
    path = _episode_file(out, spec)
    tmp = path.with_suffix(".tmp.npz")
    np.savez_compressed(tmp, x=cells["x"], y=cells["y"], group=cells["group"],
                        key=cells["key"], outcome=cells["record"]["outcome"])  # fmt: skip
    tmp.rename(path)  # whole or absent
    y = cells["y"]
    return spec, {"passable": int((y == 0).sum()), "rigid": int((y == 1).sum()),
                  "outcome": cells["record"]["outcome"]}  # fmt: skip


def load(folder: Path) -> tuple[np.ndarray, np.ndarray, list[str]]:
    x, y, _, files = load_groups(folder)
    return x, y, files


def load_groups(folder: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[str]]:
    """x, y and each cell's bump: (M, 2) episode (its file's index) and contact (-1 for a
    passable cell, and for every cell of a file collected before contacts were kept)."""
    files = sorted(folder.glob("*.npz"))
    files = [f for f in files if not f.name.endswith(".tmp.npz")]
    if not files:
        raise FileNotFoundError(f"{folder}: no labelled episodes (run `collect` first)")
    data = [np.load(f) for f in files]
    bump = [np.stack([np.full(len(d["y"]), k, np.int32),
                      d["group"] if "group" in d else np.full(len(d["y"]), -1, np.int32)], 1)
            for k, d in enumerate(data)]  # fmt: skip
    return (np.concatenate([d["x"] for d in data]), np.concatenate([d["y"] for d in data]),
            np.concatenate(bump), [f.name for f in files])  # fmt: skip


def clean(
    x: np.ndarray, y: np.ndarray, bump: np.ndarray, keep: float, config=None, folds: int = 5
) -> np.ndarray:
    """The labels with each bump's least rigid-looking cells left out (-1): a bump labels
    every cell of the ring ahead of the body, and the part it met is only some of them
    (grass beside a rock is in the ring too). A multiple-instance reading: the trees,
    fitted on the other folds of episodes (never on the cell's own), give each cell of a
    bump P(rigid); the cells below `keep` times the bump's highest stay rigid, the rest
    are dropped. Passable cells (driven over, a clean label) stay as they are."""
    from hip_costmap.grass_model import fit

    if not 0.0 < keep <= 1.0:
        raise ValueError(f"keep must be in (0, 1], got {keep}")
    rigid = y == 1
    if (bump[rigid, 1] < 0).any():
        raise ValueError("rigid cells without their bump: collect again (cells of files "
                         "collected before bumps were kept cannot be cleaned)")  # fmt: skip
    p = np.zeros(len(y))
    fold = bump[:, 0] % folds
    for f in range(folds):
        held = fold == f
        if not (held & rigid).any():
            continue
        model = fit(x[~held], y[~held], config)
        p[held & rigid] = model.predict_proba(x[held & rigid].astype(np.float64))[:, 1]
    out = y.copy()
    ids = bump[rigid, 0].astype(np.int64) * 1_000_003 + bump[rigid, 1]
    order = np.unique(ids, return_inverse=True)[1]
    highest = np.zeros(order.max() + 1 if len(order) else 0)
    np.maximum.at(highest, order, p[rigid])
    dropped = p[rigid] < keep * highest[order]
    out[np.nonzero(rigid)[0][dropped]] = -1
    return out


def train(folder: Path, out: Path, rigid_kept: float, keep: float = 0.0) -> dict:
    """Fits the trees on the folder's cells (with `keep` > 0, cleaned first: clean())."""
    from hip_costmap import GrassClassifier
    from hip_costmap.grass_model import GrassModelConfig, fit, threshold_keeping, write
    from hip_eval.episode import _code_version

    version = _code_version()  # before the model file changes it
    x, y, bump, files = load_groups(folder)
    range_m = folder_range(folder)
    config = GrassModelConfig(rigid_kept=rigid_kept)
    rigid_collected = int(y.sum())
    if keep > 0:
        y = clean(x, y, bump, keep, config)
        x, y = x[y >= 0], y[y >= 0]
    model = fit(x, y, config)
    p = model.predict_proba(x.astype(np.float64))[:, 1]
    threshold = threshold_keeping(p, y, rigid_kept)
    write(model, out, threshold, range_m)
    # The C++ reads it back to the same probabilities.
    cpp = GrassClassifier(str(out)).rigid_probability(x[:2000])
    if not np.allclose(cpp, p[:2000], atol=1e-9):
        raise RuntimeError(f"{out}: the C++ classifier disagrees with scikit-learn")
    summary = {"episodes": len(files), "cells": int(len(y)), "rigid": int(y.sum()),
               "passable": int((y == 0).sum()), "threshold": threshold, "range": range_m,
               "rigid_kept": rigid_kept, "clean_keep": keep,
               "rigid_collected": rigid_collected,
               "passable_freed_on_training": round(float((p[y == 0] < threshold).mean()), 3),
               # for costmap variants that set grass_threshold
               "threshold_at_rigid_kept": {k: threshold_keeping(p, y, k)
                                           for k in (0.9, 0.95, 0.99)},
               "config": config.__dict__}  # fmt: skip
    out.with_suffix(".json").write_text(json.dumps(summary, indent=1) + "\n")
    out.with_suffix(".md").write_text(card(out, summary, folder, version))
    return summary


def card(out: Path, s: dict, folder: Path, version: str) -> str:
    """The model card beside the model: how it was made, from the training's summary."""
    from hip_costmap import CELL_FEATURES

    conditions = sorted({name.split("_")[0] for name in (p.name for p in folder.glob("*.npz"))})
    return f"""# {out.name}

- kind: the costmap's grass classifier (hip_costmap.GrassClassifier, grass_classifier.hpp):
  gradient-boosted trees over an obstacle cell's {len(CELL_FEATURES)} features
  (cell_features.hpp), P(rigid); loaded by hip_costmap_node's `grass_model` (a costmap
  variant's file, or hip_costmap.yaml)
- labels: the robot's own, never the simulator's object list (hip_eval.grass_labels):
  passable where its body drove over a cell with no contact within {CONTACT_QUIET} s,
  rigid within {CONTACT_RING} m ahead of the body at a contact (behind it reversing) and
  never driven over{_cleaned(s)}
- data: {s["episodes"]} episodes of {", ".join(conditions)} on training layouts
  {TRAINING_LAYOUTS.start}-{TRAINING_LAYOUTS.stop - 1} of `in_distribution`, cells within
  {s["range"]} m at every replan (at most {PER_REPLAN} a replan): {s["cells"]} cells,
  {s["rigid"]} rigid and {s["passable"]} passable
- trees: {s["config"]["max_iter"]}, learning rate {s["config"]["learning_rate"]},
  at most {s["config"]["max_leaf_nodes"]} leaves, seed {s["config"]["seed"]}
- threshold: P(rigid) {s["threshold"]:.4g}, which keeps {s["rigid_kept"]:.0%} of the rigid
  training cells lethal; it frees {s["passable_freed_on_training"]:.1%} of the passable ones
- range: cells within {s["range"]} m of the robot are classified
- code version: {version}
- how well it tells grass from rigid parts on development layouts, against the
  simulator's labels: bench/results/grass_cells.json (`bench/grass_cells.py`)

Reproduce:

```sh
tools/run.sh python -m hip_eval.grass_labels collect --out /tmp/grass_labels --episodes 200 \\
    --range {s["range"]}
tools/run.sh python -m hip_eval.grass_labels train /tmp/grass_labels --out {out} \\
    --rigid-kept {s["rigid_kept"]}{f" --clean {s['clean_keep']:g}" if s["clean_keep"] else ""}
```
"""


def _cleaned(s: dict) -> str:
    if not s.get("clean_keep"):
        return ""
    return (f"; cleaned (clean(), keep {s['clean_keep']:g}): of {s['rigid_collected']} rigid "
            f"cells a bump labelled, the {s['rigid']} that looked most rigid to trees fitted "
            "on other episodes stayed")  # fmt: skip


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m hip_eval.grass_labels",
                                     description=__doc__.splitlines()[0])  # fmt: skip
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("collect", help="drive the training layouts, label cells")
    c.add_argument("--out", type=Path, required=True, help="folder, one .npz an episode")
    c.add_argument("--conditions", nargs="+", default=["random", "hip"])
    c.add_argument("--episodes", type=int, default=100, help="per condition")
    c.add_argument("--workers", type=int, default=2)
    c.add_argument("--range", type=float, default=RANGE, help="m: cells kept around the robot")
    t = sub.add_parser("train", help="fit the classifier on collected cells")
    t.add_argument("folder", type=Path)
    t.add_argument(
        "--out", type=Path, required=True, help="model file, e.g. models/grass_cells.txt"
    )
    t.add_argument("--rigid-kept", type=float, default=0.99)
    t.add_argument("--clean", type=float, default=0.0, metavar="KEEP",
                   help="keep a bump's cells at KEEP x its most rigid-looking one's P(rigid) "
                        "or more (clean(); 0: every cell, as shipped)")  # fmt: skip
    args = parser.parse_args(argv)
    if args.command == "collect":
        collect(args.out, args.conditions, args.episodes, args.workers, args.range)
    else:
        print(json.dumps(train(args.folder, args.out, args.rigid_kept, args.clean), indent=1))


if __name__ == "__main__":
    sys.exit(main())
