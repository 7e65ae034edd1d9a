"""A top-down picture of the costmap the robot built while driving, over the world.

    python -m hip_costmap.picture WORLD.yaml --config hip_bringup/config/hip_costmap.yaml \\
        [--variant FILE] --seconds 20 --out docs/images/costmap.png

Drives the simulated Husky with sticky random turns, feeds its LiDAR to
hip_costmap, and draws the world (husky_sim.pictures.draw_world), C' of the
last grid (lethal black, inflation grey, unknown clear) and the path.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

import husky_sim  # noqa: E402
from hip_costmap import TraversabilityMap, param_names  # noqa: E402
from husky_sim.pictures import draw_world  # noqa: E402


def load_params(*files: Path) -> dict:
    """Core parameters from YAML files, later files overriding earlier ones."""
    params: dict = {}
    for f in files:
        params.update(yaml.safe_load(Path(f).read_text()) or {})
    return {k: float(v) for k, v in params.items() if k in param_names()}


def drive(sim: husky_sim.Simulator, costmap: TraversabilityMap, seconds: float, seed: int):
    rng = np.random.default_rng(seed)
    path, w = [], 0.0
    for k in range(int(seconds / sim.frame_dt)):
        if k % 45 == 0:
            w = rng.uniform(-0.8, 0.8)
        frame = sim.step(0.8, w)
        state = sim.state()
        path.append((state.x, state.y))
        if frame.lidar_due:
            points, _, _ = sim.lidar()
            pose = sim.lidar_pose()
            world = (points @ pose[:3, :3].T + pose[:3, 3]).astype(np.float32)
            costmap.insert_scan(world, pose[:3, 3], state.pose)
    costmap.update_grid()
    return np.array(path)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("world", type=Path)
    parser.add_argument("--config", type=Path, required=True, help="hip_costmap.yaml")
    parser.add_argument(
        "--variant", type=Path, help="a file of overrides, e.g. *_grass_lethal.yaml"
    )
    parser.add_argument("--layout-seed", type=int, default=0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--out", type=Path, default=Path("costmap.png"))
    args = parser.parse_args(argv)
    sim = husky_sim.Simulator(str(args.world), args.layout_seed)
    sim.reset(args.seed)
    files = [args.config] + ([args.variant] if args.variant else [])
    params = load_params(*files)
    costmap = TraversabilityMap(params)
    path = drive(sim, costmap, args.seconds, args.seed)

    raw = costmap.raw().astype(float)
    res, n = costmap.resolution, costmap.cells
    ox, oy = costmap.origin
    overlay = np.zeros((n, n, 4))
    inflated = (raw > 0) & (raw < 253)
    overlay[inflated] = np.stack(
        [np.zeros(inflated.sum())] * 3 + [0.25 + 0.5 * raw[inflated] / 252], 1
    )
    overlay[raw >= 253] = (0, 0, 0, 1)
    overlay[raw == 255] = (0, 0, 0, 0)
    free = raw == 0
    overlay[free] = (1, 1, 1, 0.18)

    fig, ax = plt.subplots(figsize=(7.5, 7.5), dpi=120)
    draw_world(ax, sim.world_info())
    ax.imshow(
        overlay,
        origin="lower",
        extent=(ox, ox + n * res, oy, oy + n * res),
        interpolation="nearest",
    )
    ax.plot(path[:, 0], path[:, 1], color="red", linewidth=1.5, label="driven path")
    ax.set_xlim(ox, ox + n * res)
    ax.set_ylim(oy, oy + n * res)
    band = f"height band [{params['band_min']:.2f}, {params['band_max']:.2f}] m"
    ax.set_title(
        f"costmap after {args.seconds:.0f} s: lethal black, inflation grey, seen white\n"
        f"{args.world.stem}, {band}",
        fontsize=9,
    )
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    plt.close(fig)
    print(args.out)


if __name__ == "__main__":
    main()
