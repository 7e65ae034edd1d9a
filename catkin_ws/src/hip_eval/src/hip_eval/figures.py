"""The report's pictures: the paper's Fig. 4 (success by method), the phi sweep, and
scenes with the library coloured by each cost term (the paper's Fig. 6).

`python -m hip_eval.figures --results docs/results/campaign.jsonl --out docs/images`
"""

from __future__ import annotations

import argparse
import math
from dataclasses import asdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from hip_eval import stats  # noqa: E402
from hip_eval.campaign import parse_condition  # noqa: E402
from hip_eval.episode import EpisodeSpec, planner_config, run_episode, with_phi  # noqa: E402
from hip_learner.frames import to_world_frame  # noqa: E402
from hip_planner import DEFAULT_PHI, DEFAULT_PHI_UNFAMILIAR  # noqa: E402

PHIS = tuple(sorted({0.0, 0.25, 0.5, DEFAULT_PHI, 0.9, 1.0}))  # 0 the Learner, 1 Costmap-only


def fixed_phi_condition(phi: float) -> str:
    """The campaign condition that ran HIP's equation with this fixed phi."""
    return {0.0: "learner", DEFAULT_PHI: "hip", 1.0: "costmap"}.get(phi, f"hip,phi={phi:g}")


def adaptive_phi_condition(phi: float) -> str:
    """The condition of HIP with adaptive phi that starts at this phi (stats.condition_name)."""
    return "hip" + (f",phi={phi:g}" if phi != DEFAULT_PHI else "") + ",adaptive_phi=1"


def ramp_start(condition: str) -> float:
    """The phi a HIP condition starts from (its fixed phi, or where its ramp starts)."""
    return float(parse_condition(condition).get("phi", DEFAULT_PHI))


def ramp_top(condition: str) -> float:
    """The phi an adaptive HIP condition rises to (its phi_unfamiliar, else the default)."""
    return float(parse_condition(condition).get("phi_unfamiliar", DEFAULT_PHI_UNFAMILIAR))


def is_adaptive(condition: str) -> bool:
    """Whether a condition runs adaptive phi (its adaptive_phi setting, not a substring)."""
    return bool(parse_condition(condition).get("adaptive_phi", False))


ADAPTIVE_PHI = adaptive_phi_condition(DEFAULT_PHI)  # from the paper's phi* (campaign v4's HIP)
# HIP as hip_planner.yaml ships it: the condition the report calls "HIP" by default, named
# as its records are (what with_phi states, as stats.condition_name names it)
SHIPPED_HIP = stats.condition_name({
    **asdict(with_phi(EpisodeSpec("in_distribution", 0, 0, "hip"))),
    "adaptive_phi_used": bool(planner_config()["adaptive_phi"]),
})  # fmt: skip


def methods(hip: str = SHIPPED_HIP) -> list[str]:
    """The methods of the figures and tables, with `hip` the condition called HIP."""
    return ["random", "straight", "bc", "costmap", "learner", hip, "oracle", stats.STRONG_ORACLE]


def labels(hip: str = SHIPPED_HIP) -> dict[str, str]:
    return {"random": "Random", "straight": "Straight", "bc": "BC", "costmap": "Costmap",
            "learner": "Learner", hip: "HIP", "oracle": "Oracle (paper's)",
            stats.STRONG_ORACLE: "Oracle + slopes"}  # fmt: skip


def adaptive_phi_ramp() -> dict[str, float]:
    """Adaptive phi as shipped (hip_planner.yaml): phi at unfamiliarity_low or below,
    rising linearly to phi_unfamiliar at unfamiliarity_high."""
    config = planner_config()
    keys = ("phi", "phi_unfamiliar", "unfamiliarity_low", "unfamiliarity_high")
    return {k: float(config[k]) for k in keys}


# Scenes for the cost-term figure: (world, layout, seed, replan), development layouts
# of the sparse benchmark (docs/RESULTS.md's campaign).
SCENES = [("in_distribution_sparse", 50, 1, 6), ("out_of_distribution_sparse", 50, 2, 5),
          ("in_distribution_sparse", 51, 3, 4)]  # fmt: skip


def world_label(world: str) -> str:
    """'out_of_distribution' -> 'out of distribution'; '..._sparse' -> '... (sparse)',
    '..._autumn' -> '... (autumn colours)'."""
    for suffix, label in (("_sparse", " (sparse)"), ("_autumn", " (autumn colours)")):
        if world.endswith(suffix):
            return world.removesuffix(suffix).replace("_", " ") + label
    return world.replace("_", " ")


def benchmark_worlds(records: list[dict]) -> dict[str, str]:
    """The worlds of a results file with their labels, in distribution first."""
    names = sorted({r["world"] for r in records}, key=lambda w: (not w.startswith("in_"), w))
    return {w: world_label(w) for w in names}


def success_bars(summary: dict, out: Path, worlds: dict[str, str], hip: str = SHIPPED_HIP) -> None:
    """Success normalised by the oracle, per method, in and out of distribution (Fig. 4): by
    the strong oracle where it ran (stats.ORACLES); `hip` is the condition called HIP."""
    shown, names = methods(hip), labels(hip)
    fig, ax = plt.subplots(figsize=(8, 3.6))
    width = 0.38
    for j, world in enumerate(worlds):
        entries = summary.get(world, {})
        rates, errors = [], [[], []]
        normaliser = next((entries[o] for o in stats.ORACLES if o in entries), {})
        for m in shown:
            e = entries.get(m)
            oracle = normaliser.get("rate") or math.nan
            rate = e["rate"] / oracle if e else math.nan
            lo, hi = (e["ci95"][0] / oracle, e["ci95"][1] / oracle) if e else (math.nan,) * 2
            rates.append(rate)
            errors[0].append(max(rate - lo, 0.0))  # Wilson's bound at k = n rounds below 1
            errors[1].append(max(hi - rate, 0.0))
        x = np.arange(len(shown)) + (j - 0.5) * width
        ax.bar(x, rates, width, yerr=errors, capsize=3, label=worlds[world])
    ax.set_xticks(np.arange(len(shown)), [names[m] for m in shown])
    ax.set_ylabel("success / oracle's success")
    ax.axhline(1.0, color="grey", linewidth=0.8, linestyle=":")
    ax.legend(fontsize=8)
    ax.set_title("Success normalised by the oracle (95% Wilson intervals)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def phi_sweep(summary: dict, out: Path, worlds: dict[str, str], hip: str = SHIPPED_HIP) -> None:
    """Success (raw, with intervals) against phi: 0 = learner, DEFAULT_PHI = hip, 1 = costmap;
    adaptive phi (`hip`'s ramp, else the paper's phi*'s) as a star."""
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    ramp = hip if is_adaptive(hip) else ADAPTIVE_PHI
    adaptive_x = ramp_start(ramp) + 0.05  # it starts there and rises: just right of it
    for world, label in worlds.items():
        entries = summary.get(world, {})
        points = []
        for phi in PHIS:
            name = fixed_phi_condition(phi)
            if name in entries:
                points.append((phi, entries[name]["rate"], *entries[name]["ci95"]))
        if points:
            p = np.array(points)
            yerr = np.maximum([p[:, 1] - p[:, 2], p[:, 3] - p[:, 1]], 0.0)
            line = ax.errorbar(p[:, 0], p[:, 1], yerr=yerr,
                               marker="o", capsize=3, label=label)  # fmt: skip
            adaptive = entries.get(ramp)
            if adaptive:
                lo, hi = adaptive["ci95"]
                ax.errorbar([adaptive_x], [adaptive["rate"]], color=line[0].get_color(),
                            yerr=[[max(adaptive["rate"] - lo, 0)], [max(hi - adaptive["rate"], 0)]],
                            marker="*", markersize=10, capsize=3, linestyle="none",
                            label=f"{label}, adaptive φ")  # fmt: skip
    ax.set_xlabel("φ (0: learner only, 1: costmap only)")
    ax.set_ylabel("success rate")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def unfamiliarity_histogram(
    records: list[dict], out: Path, worlds: dict[str, str], hip: str = SHIPPED_HIP
) -> bool:
    """Histogram of HIP's episodes by the learner's largest unfamiliarity in the episode,
    one per world; False (nothing drawn) without measured episodes."""
    values = {w: [top for _, top in stats.unfamiliarity(records, w, hip)] for w in worlds}
    if not any(values.values()):
        return False
    fig, ax = plt.subplots(figsize=(5.5, 3.2))
    top = max(max(v) for v in values.values() if v)
    bins = np.linspace(0.0, max(top, 2.5), 26)
    for world, v in values.items():
        if v:
            ax.hist(v, bins=bins, histtype="step", linewidth=1.5,
                    label=f"{worlds[world]} ({len(v)} episodes)")  # fmt: skip
    ramp = adaptive_phi_ramp()
    for u in (ramp["unfamiliarity_low"], ramp["unfamiliarity_high"]):
        ax.axvline(u, color="grey", linewidth=0.8, linestyle=":")
    ax.set_xlabel("largest unfamiliarity of the learner in a HIP episode")
    ax.set_ylabel("episodes")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return True


def _snapshot(world: str, layout: int, seed: int, replan: int) -> dict:
    """Runs HIP to its `replan`-th replan and keeps what the figure draws."""
    snap: dict = {}

    def grab(ctx):
        nav = ctx["navigator"]
        if nav.status.replans < replan:
            return False
        costs, index = nav.last_costs()
        pose = ctx["pose"]
        paths = to_world_frame(ctx["library"].positions(), pose)  # (K, H, 2) odom frame
        paths = np.concatenate([np.broadcast_to(pose[:2], (len(paths), 1, 2)), paths], 1)
        snap.update(
            costs=costs,
            index=index,
            paths=to_world_frame(paths, ctx["map_from_odom"]),
            robot=to_world_frame(np.array(pose[:2]), ctx["map_from_odom"]),
            info=ctx["sim"].world_info(),
            camera=ctx["sim"].camera()[0],
        )
        return True

    run_episode(EpisodeSpec(world, layout, seed, "hip"), on_replan=grab)
    return snap


def cost_scenes(out: Path, scenes=SCENES) -> None:
    """Each scene: the camera frame, then the library coloured by the learned, costmap,
    directive and total cost (blue cheap, yellow dear; the chosen one red)."""
    from husky_sim.pictures import draw_world

    # Navigator.last_costs() columns: directive, learned, costmap, total.
    panels = [(1, "learned −log q"), (2, "costmap Σ C"), (0, "directive"), (3, "total (eq. 1)")]
    fig, axes = plt.subplots(len(scenes), 5, figsize=(17, 3.5 * len(scenes)), squeeze=False)
    for row, (world, layout, seed, replan) in zip(axes, scenes, strict=True):
        snap = _snapshot(world, layout, seed, replan)
        row[0].imshow(snap["camera"])
        row[0].set_title(f"{world_label(world)}, layout {layout}, seed {seed}", fontsize=8)
        row[0].axis("off")
        for (col, title), ax in zip(panels, row[1:], strict=True):
            draw_world(ax, snap["info"], legend=False)
            values = snap["costs"][:, col]
            finite = values[np.isfinite(values)]
            lo, hi = (finite.min(), finite.max()) if len(finite) else (0.0, 1.0)
            for k in np.argsort(-values):  # dearest first, cheapest on top
                t = (values[k] - lo) / (hi - lo) if hi > lo else 0.0
                ax.plot(*snap["paths"][k].T, color=plt.cm.viridis(t), linewidth=0.8)
            ax.plot(*snap["paths"][snap["index"]].T, color="red", linewidth=2.2)
            rx, ry = snap["robot"]
            ax.plot(rx, ry, "o", color="white", markeredgecolor="black", markersize=6)
            ax.set_xlim(rx - 3.5, rx + 3.5)
            ax.set_ylim(ry - 3.5, ry + 3.5)
            ax.set_title(f"{title} ({lo:.3g} … {hi:.3g})", fontsize=8)
            ax.set_xticks([])
            ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def compare_paths(world: str, layout: int, seed: int, methods: list[str], out: Path) -> dict:
    """One start/goal pair: the world from above and the path each method drove there
    (the benchmark's picture of what a method meets). Returns the records."""
    from hip_eval.episode import start_and_goal
    from husky_sim.pictures import draw_world

    records = {m: run_episode(EpisodeSpec(world, layout, seed, m), trace=True) for m in methods}
    sim, start, goal, _ = start_and_goal(EpisodeSpec(world, layout, seed, methods[0]))
    pad = 6.0
    width = abs(goal[0] - start.x) + 2 * pad
    height = abs(goal[1] - start.y) + 2 * pad
    fig, ax = plt.subplots(figsize=(8.0, max(4.0, 8.0 * height / width)), dpi=120)
    draw_world(ax, sim.world_info())
    classes = ax.get_legend()  # the world's, kept beside the paths'
    colours = ["red", "cyan", "orange", "magenta"]
    for m, colour in zip(methods, colours, strict=False):
        r = records[m]
        path = np.array(r["trace"])
        verdict = "reached the goal" if r["success"] else r["failure"]
        ax.plot(path[:, 0], path[:, 1], color=colour, linewidth=2.2,
                label=f"{labels().get(m, m)}: {verdict}, {r['time']:.0f} s")  # fmt: skip
        ax.plot(*path[-1], marker="x", color=colour, markersize=9, markeredgewidth=2.5)
    ax.plot(start.x, start.y, marker="o", color="white", markeredgecolor="black",
            markersize=9, linestyle="none", label="start")  # fmt: skip
    ax.plot(*goal, marker="*", color="yellow", markeredgecolor="black", markersize=16,
            linestyle="none", label="goal")  # fmt: skip
    ax.set_xlim(min(start.x, goal[0]) - pad, max(start.x, goal[0]) + pad)
    ax.set_ylim(min(start.y, goal[1]) - pad, max(start.y, goal[1]) + pad)
    ax.legend(loc="lower left", fontsize=8, framealpha=0.85)
    if classes is not None:
        ax.add_artist(classes)
    ax.set_title(f"{world_label(world)}, development layout {layout}, seed {seed}", fontsize=9)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return records


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", type=Path, nargs="*", default=[])
    parser.add_argument("--out", type=Path, default=Path("docs/images"))
    parser.add_argument("--scenes", action="store_true", help="also the cost-term scenes")
    parser.add_argument(
        "--compare",
        nargs=3,
        metavar=("WORLD", "LAYOUT", "SEED"),
        help="draw the paths of --methods (Straight's and the Oracle's) for one start/goal pair",
    )
    parser.add_argument("--methods", nargs="+", default=["straight", "oracle"])
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    from hip_eval.campaign import read_records

    records = read_records(*args.results)
    if records:
        summary = stats.summarise(records)
        worlds = benchmark_worlds(records)
        success_bars(summary, args.out / "results_success.png", worlds)
        phi_sweep(summary, args.out / "results_phi.png", worlds)
    if args.scenes:
        cost_scenes(args.out / "results_cost_terms.png")
    if args.compare:
        world, layout, seed = args.compare[0], int(args.compare[1]), int(args.compare[2])
        records = compare_paths(world, layout, seed, args.methods,
                                args.out / f"{world}_{'_vs_'.join(args.methods)}.png")  # fmt: skip
        for m, r in records.items():
            verdict = "reached the goal" if r["success"] else r["failure"]
            print(f"[compare] {m}: {verdict} after {r['time']:.1f} s, {r['path_length']:.1f} m")


if __name__ == "__main__":
    main()
