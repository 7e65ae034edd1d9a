"""What a benchmark world asks of a planner, computed from the world files alone.

    python -m hip_eval.world_stats [--worlds in_distribution ...] [--out FILE]

For the start/goal pairs the evaluation draws (episode seed k on layout
first_layout + k // per_layout, `episode.start_and_goal`), it reports how often the
straight start -> goal segment, swept by the Husky's width, crosses

- tall grass (`grass_crossing_fraction`): any passable class;
- a bush or rock (`rigid_crossing_fraction`): a rigid, not novel part no taller than the
  tallest passable part, the obstacles no LiDAR height band tells from grass;
- a novel obstacle (`novel_crossing_fraction`): a class whose label starts "novel";
- any rigid part at all, trees included (`any_rigid_crossing_fraction`).

The defaults are the development layouts 50-59 (ten pairs each), where the benchmark
worlds are calibrated; `make world-stats` writes bench/results/world_stats.json.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

import husky_sim
from hip_eval.episode import EpisodeSpec, start_and_goal, world_sha256

HALF_WIDTH = 0.335  # m: half the Husky A200's overall width (0.67 m)
STEP = 0.05  # m between samples of the segment
WORLDS = [
    "in_distribution",
    "out_of_distribution",
    "in_distribution_sparse",
    "out_of_distribution_sparse",
]


def footprint_distance(points: np.ndarray, prims: list[husky_sim.Primitive]) -> np.ndarray:
    """(len(prims), len(points)) distances from each point to each primitive's footprint
    (negative inside), as husky_sim's Primitive::footprintDistance."""
    if not prims:
        return np.zeros((0, len(points)))
    base = np.array([p.base[:2] for p in prims])
    d = points[None, :, :] - base[:, None, :]
    out = np.linalg.norm(d, axis=2) - np.array([p.radius for p in prims])[:, None]
    boxes = [k for k, p in enumerate(prims) if p.shape == "box"]
    if boxes:
        yaw = np.array([prims[k].yaw for k in boxes])[:, None]
        half = np.array([[prims[k].length / 2, prims[k].width / 2] for k in boxes])
        c, s = np.cos(yaw), np.sin(yaw)
        lx = c * d[boxes, :, 0] + s * d[boxes, :, 1]
        ly = -s * d[boxes, :, 0] + c * d[boxes, :, 1]
        qx, qy = np.abs(lx) - half[:, :1], np.abs(ly) - half[:, 1:]
        outside = np.hypot(np.maximum(qx, 0), np.maximum(qy, 0))
        out[boxes] = outside + np.minimum(np.maximum(qx, qy), 0)
    return out


def primitive_groups(info: husky_sim.WorldInfo) -> dict[str, list[husky_sim.Primitive]]:
    """The world's primitives by what a crossing of them means (see the module doc)."""
    classes = info.classes
    prims = info.primitives
    grass = [p for p in prims if not classes[p.class_index].rigid]
    tallest_grass = max((p.height for p in grass), default=0.0)
    rigid = [p for p in prims if p.rigid]

    def novel(p: husky_sim.Primitive) -> bool:
        return classes[p.class_index].label.startswith("novel")

    return {
        "grass": grass,
        "rigid": [p for p in rigid if not novel(p) and p.height <= tallest_grass],
        "novel": [p for p in rigid if novel(p)],
        "any_rigid": rigid,
    }


def crossings(info: husky_sim.WorldInfo, start: tuple, goal: tuple, half_width: float = HALF_WIDTH,
              groups: dict | None = None) -> dict:  # fmt: skip
    """{group: whether the straight segment start -> goal, swept by the robot, touches it}.
    `groups`: primitive_groups(info), when the caller has it already."""
    a, b = np.asarray(start[:2], float), np.asarray(goal[:2], float)
    n = max(2, int(np.ceil(np.linalg.norm(b - a) / STEP)) + 1)
    points = a + np.linspace(0.0, 1.0, n)[:, None] * (b - a)
    # Only the primitives near the segment's bounding box need the full distance.
    reach = half_width + 4.0
    lo, hi = np.minimum(a, b) - reach, np.maximum(a, b) + reach
    out = {}
    for group, prims in (groups or primitive_groups(info)).items():
        bases = np.array([p.base[:2] for p in prims]).reshape(-1, 2)
        mask = np.all((bases >= lo) & (bases <= hi), axis=1)
        near = [p for p, m in zip(prims, mask, strict=True) if m]
        out[group] = bool((footprint_distance(points, near) < half_width).any())
    return out


def world_stats(world: str, episodes: int = 100, first_layout: int = 50,
                per_layout: int = 10) -> dict:  # fmt: skip
    """The crossing fractions of one world over its first `episodes` start/goal pairs."""
    counts = {"grass": 0, "rigid": 0, "novel": 0, "any_rigid": 0}
    lengths = []
    infos: dict[int, husky_sim.WorldInfo] = {}
    groups: dict[int, dict] = {}
    sims: dict[int, husky_sim.Simulator] = {}
    for k in range(episodes):
        layout = first_layout + k // per_layout
        spec = EpisodeSpec(world, layout, k, "straight")
        sim, start, goal, _ = start_and_goal(spec, sims.get(layout))
        if layout not in infos:  # one world_info and grouping per layout, not per pair
            sims[layout], infos[layout] = sim, sim.world_info()
            groups[layout] = primitive_groups(infos[layout])
        crossed = crossings(infos[layout], (start.x, start.y), goal, groups=groups[layout])
        for group, hit in crossed.items():
            counts[group] += hit
        lengths.append(float(np.hypot(goal[0] - start.x, goal[1] - start.y)))
    density: dict[str, list[float]] = {}  # objects per 100 m^2 inside the geofence, per layout
    for layout, info in infos.items():
        x0, x1, y0, y1 = info.geofence
        for group, prims in groups[layout].items():
            inside = {p.object_index for p in prims
                      if x0 <= p.base[0] <= x1 and y0 <= p.base[1] <= y1}  # fmt: skip
            density.setdefault(group, []).append(100 * len(inside) / ((x1 - x0) * (y1 - y0)))
    return {
        "world_file_sha256": world_sha256(world),
        "episodes": episodes,
        "layouts": [first_layout, first_layout + (episodes - 1) // per_layout],
        "mean_line_length_m": round(float(np.mean(lengths)), 2),
        **{f"{g}_crossing_fraction": round(c / episodes, 3) for g, c in counts.items()},
        # Objects per 100 m^2 inside the geofence (a grass tuft is an object), layout mean.
        "objects_per_100m2": {g: round(float(np.mean(v)), 2) for g, v in density.items()},
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--worlds", nargs="+", default=WORLDS)
    parser.add_argument("--episodes", type=int, default=100, help="start/goal pairs per world")
    parser.add_argument("--first-layout", type=int, default=50, help="development: 50-59")
    parser.add_argument("--per-layout", type=int, default=10)
    parser.add_argument("--out", type=Path, help="JSON file (default: print)")
    args = parser.parse_args(argv)
    from hip_learner.export import code_version

    result = {
        w: world_stats(w, args.episodes, args.first_layout, args.per_layout) for w in args.worlds
    }
    result["commit"] = code_version()  # what a result file says it was measured at
    text = json.dumps(result, indent=1)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
