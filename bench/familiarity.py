#!/usr/bin/env python3
"""Does the learner's unfamiliarity rise in front of what it never saw?

On development layouts 50-59 of both dense worlds and the autumn one the robot is placed facing one
object of each class, 1.5-3.5 m from its footprint (the collector's facing starts),
and in the open (no rigid part within 4 m, facing a random way); each frame's
unfamiliarity (hip_learner.familiarity: Mahalanobis distance of the model's image
feature in units of its training frames' 95th percentile) is recorded with the
class in view. Writes bench/results/familiarity.json and docs/images/familiarity.png
(another model: `--model`, its statistics beside it, and `--out`, `--figure`).

    tools/run.sh python bench/familiarity.py [--per-class 40] [--model models/X.pt]
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import numpy as np
from timing import measured_at

import husky_sim
from hip_eval.episode import world_file
from hip_learner.familiarity import Familiarity, image_features
from hip_learner.inference import LoadedModel, familiarity_path

ROOT = Path(__file__).resolve().parents[1]
WORLDS = ("in_distribution", "out_of_distribution", "in_distribution_autumn")
LAYOUTS = range(50, 60)


def frames(world: str, per_class: int, seed: int):
    """Yields (class name, rgb, depth): per_class frames per class over the layouts, and
    per_class frames in the open."""
    rng = np.random.default_rng(seed)
    per_layout = max(1, -(-per_class // len(LAYOUTS)))
    for layout in LAYOUTS:
        sim = husky_sim.Simulator(str(world_file(world)), layout)
        info = sim.world_info()
        by_class = defaultdict(list)
        for p in info.primitives:
            cls = info.classes[p.class_index]
            if p.rigid or not cls.rigid:  # not a canopy
                radius = p.radius if p.shape != "box" else 0.5 * min(p.length, p.width)
                by_class[cls.name].append((p.base[0], p.base[1], radius))
        g = info.geofence
        poses = []
        for name, objects in sorted(by_class.items()):
            kept = tries = 0
            while kept < per_layout and tries < 400:
                tries += 1
                x, y, r = objects[rng.integers(len(objects))]
                bearing = rng.uniform(-np.pi, np.pi)
                d = r + rng.uniform(1.5, 3.5)
                sx, sy = x - d * np.cos(bearing), y - d * np.sin(bearing)
                if sim.inside_geofence(sx, sy) and sim.rigid_clearance(sx, sy) >= 0.7:
                    poses.append((name, sx, sy, bearing + rng.uniform(-0.15, 0.15)))
                    kept += 1
        kept = tries = 0
        while kept < per_layout and tries < 2000:
            tries += 1
            sx, sy = (
                rng.uniform(g[0], g[1]),
                rng.uniform(g[2], g[3]),
            )  # (x_min, x_max, y_min, y_max)
            if sim.inside_geofence(sx, sy) and sim.rigid_clearance(sx, sy) >= 4.0:
                poses.append(("open", sx, sy, rng.uniform(-np.pi, np.pi)))
                kept += 1
        for name, sx, sy, yaw in poses:
            sim.reset_at(float(sx), float(sy), float(yaw), seed=int(rng.integers(1 << 31)))
            sim.step(0.0, 0.0)
            rgb, depth, _ = sim.camera()
            yield name, rgb, depth


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default=str(ROOT / "models" / "dim_rgbd.pt"))
    parser.add_argument("--statistics", help="default: <model>_familiarity.npz beside it")
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "familiarity.json")
    parser.add_argument("--figure", type=Path, default=ROOT / "docs" / "images" / "familiarity.png")
    parser.add_argument("--per-class", type=int, default=40)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    model = LoadedModel(args.model, "dim")
    if args.statistics is None:
        args.statistics = str(familiarity_path(args.model))
    familiarity = Familiarity.load(args.statistics)
    values: dict = {w: defaultdict(list) for w in WORLDS}
    for world in WORLDS:
        for name, rgb, depth in frames(world, args.per_class, args.seed):
            f = image_features(model.module, rgb[None], depth[None], model.config,
                               familiarity.layer)  # fmt: skip
            values[world][name].append(float(familiarity.unfamiliarity(f)[0]))
    summary = {
        w: {
            name: {
                "n": len(v),
                "median": float(np.median(v)),
                "p90": float(np.percentile(v, 90)),
                "share_above_1": float(np.mean(np.array(v) > 1.0)),
            }
            for name, v in sorted(classes.items())
        }
        for w, classes in values.items()
    }
    out, args.figure = args.out.resolve(), args.figure.resolve()
    command = "tools/run.sh python bench/familiarity.py"
    if Path(args.model).name != "dim_rgbd.pt":
        command += (f" --model models/{Path(args.model).name} --out {out.relative_to(ROOT)}"
                    f" --figure {args.figure.relative_to(ROOT)}")  # fmt: skip
    out.write_text(json.dumps({"summary": summary, "model": Path(args.model).name,
                               "statistics": Path(args.statistics).name, "layouts": [50, 59],
                               "per_class": args.per_class, "seed": args.seed,
                               "commit": measured_at(),
                               "command": command},
                              indent=2) + "\n")  # fmt: skip
    print(json.dumps(summary, indent=1))
    figure(values, args.figure)


def figure(values: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(values), figsize=(6 * len(values), 4), sharey=True)
    for ax, (world, classes) in zip(axes, values.items(), strict=True):
        names = sorted(classes, key=lambda n: (n != "open", n))
        ax.boxplot([classes[n] for n in names], showfliers=False)
        ax.set_xticks(range(1, len(names) + 1), names, rotation=30, fontsize=8)
        ax.axhline(1.0, color="grey", lw=0.8, ls="--")
        ax.set_title(f"{world} (development layouts 50-59)", fontsize=9)
    axes[0].set_ylabel("unfamiliarity (1 = training frames' 95th percentile)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
