"""Pictures of a husky_sim world: a top-down map and camera RGB / depth frames.

    python -m husky_sim.pictures WORLD.yaml --layout-seed 0 --out docs/ [--seed 3]

writes ``<world>_top.png``, ``<world>_rgb.png`` and ``<world>_depth.png``.
``draw_world`` is reused by other tools that draw on top of a world map.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LightSource  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

from husky_sim import Primitive, RobotState, Simulator, WorldInfo  # noqa: E402


def _footprint(prim: Primitive, **style):
    x, y = prim.base[:2]
    if prim.shape == "box":
        c, s = np.cos(prim.yaw), np.sin(prim.yaw)
        hx, hy = prim.length / 2, prim.width / 2
        corners = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
        return Polygon([(x + c * a - s * b, y + s * a + c * b) for a, b in corners], **style)
    return Circle((x, y), prim.radius, **style)


def draw_world(ax, info: WorldInfo, legend: bool = True) -> None:
    """Draws terrain shading, every primitive in its class colour and the geofence."""
    heights = info.heights
    res = info.terrain_resolution
    ox, oy = info.terrain_origin
    extent = (
        ox - res / 2,
        ox + res * (heights.shape[1] - 0.5),
        oy - res / 2,
        oy + res * (heights.shape[0] - 0.5),
    )
    shade = LightSource(azdeg=315, altdeg=40).hillshade(heights, vert_exag=3, dx=res, dy=res)
    base = np.asarray(info.terrain_color, dtype=float)
    ax.imshow(
        base * (0.55 + 0.45 * shade[..., None]),
        origin="lower",
        extent=extent,
        interpolation="bilinear",
    )
    # Low parts first, canopies (overhead, not obstacles) last and translucent.
    prims, classes = info.primitives, info.classes
    order = sorted(range(len(prims)), key=lambda k: prims[k].base[2])
    for k in order:
        prim = prims[k]
        cls = classes[prim.class_index]
        color = cls.part_colors[prim.part_index]
        overhead = not prim.rigid and cls.rigid
        ax.add_patch(
            _footprint(
                prim,
                facecolor=color,
                edgecolor="black" if prim.rigid else "none",
                linewidth=0.3,
                alpha=0.35 if overhead else 0.95,
            )
        )
    x0, x1, y0, y1 = info.geofence
    ax.add_patch(
        Rectangle(
            (x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="white", linestyle="--", linewidth=1.2
        )
    )
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if legend:
        handles = [
            Rectangle(
                (0, 0),
                1,
                1,
                facecolor=c.part_colors[0],
                edgecolor="black" if c.rigid else "none",
                label=f"{c.name} ({'rigid' if c.rigid else 'passable'})",
            )
            for c in classes
        ]
        handles.append(
            Rectangle((0, 0), 1, 1, fill=False, edgecolor="white", linestyle="--", label="geofence")
        )
        ax.legend(handles=handles, loc="upper right", fontsize=7, framealpha=0.8)


def save_world_png(sim: Simulator, path: Path, robot: RobotState | None = None) -> None:
    info = sim.world_info()
    fig, ax = plt.subplots(figsize=(7, 7), dpi=120)
    draw_world(ax, info)
    if robot is not None:
        ax.plot(
            robot.x,
            robot.y,
            marker=(3, 0, np.degrees(robot.yaw) - 90),
            markersize=12,
            color="red",
            label="robot",
        )
    ax.set_title(f"{info.name} (layout seed {info.layout_seed})")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def save_camera_pngs(sim: Simulator, rgb_path: Path, depth_path: Path) -> None:
    rgb, depth, _ = sim.camera()
    plt.imsave(rgb_path, np.kron(rgb, np.ones((4, 4, 1), dtype=np.uint8)))
    finite = np.where(np.isfinite(depth), depth, np.nan)
    fig, ax = plt.subplots(figsize=(4.6, 4), dpi=120)
    image = ax.imshow(finite, cmap="viridis_r", vmin=0, vmax=np.nanmax(finite))
    ax.set_title("depth [m] (white: beyond range)")
    ax.axis("off")
    fig.colorbar(image, ax=ax, fraction=0.046)
    fig.tight_layout()
    fig.savefig(depth_path)
    plt.close(fig)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("world", type=Path, help="world YAML file")
    parser.add_argument("--layout-seed", type=int, default=0)
    parser.add_argument("--seed", type=int, default=0, help="episode seed of the start pose")
    parser.add_argument("--x", type=float, help="start x instead of a seeded start")
    parser.add_argument("--y", type=float, default=0.0)
    parser.add_argument("--yaw", type=float, default=0.0)
    parser.add_argument("--out", type=Path, default=Path("."))
    args = parser.parse_args(argv)
    sim = Simulator(str(args.world), args.layout_seed)
    if args.x is not None:
        sim.reset_at(args.x, args.y, args.yaw)
    else:
        sim.reset(args.seed)
    sim.step(0.0, 0.0)
    args.out.mkdir(parents=True, exist_ok=True)
    stem = args.world.stem
    save_world_png(sim, args.out / f"{stem}_top.png", robot=sim.state())
    save_camera_pngs(sim, args.out / f"{stem}_rgb.png", args.out / f"{stem}_depth.png")
    for suffix in ("top", "rgb", "depth"):
        print(args.out / f"{stem}_{suffix}.png")


if __name__ == "__main__":
    main()
