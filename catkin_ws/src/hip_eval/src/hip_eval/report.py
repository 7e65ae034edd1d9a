"""The tables of docs/RESULTS.md, from the raw per-episode records.

`python -m hip_eval.report docs/results/campaign.jsonl --doc docs/RESULTS.md` rewrites
the part of the document between `<!-- tables -->` and `<!-- /tables -->` (the prose
around it is written by hand) and the figures beside it; `--marker NAME` writes between
`<!-- NAME -->` and `<!-- /NAME -->` instead (one document, several campaigns) and
`--prefix` names its figures.
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from hip_eval import stats
from hip_eval.campaign import read_records
from hip_eval.figures import (
    ADAPTIVE_PHI,
    PHIS,
    SHIPPED_HIP,
    adaptive_phi_condition,
    benchmark_worlds,
    fixed_phi_condition,
    is_adaptive,
    labels,
    methods,
    phi_sweep,
    ramp_start,
    ramp_top,
    success_bars,
    unfamiliarity_histogram,
)
from hip_planner import DEFAULT_PHI, FAILURE_CODES

# What the paper reports (normalised by its oracle, whose raw success was 0.72).
PAPER_ABLATION = {"dim_rgbd.pt": 0.76, "dim_rgb.pt": 0.60, "dim_depth.pt": 0.65}
PAPER_FORM = "hip,costmap_variant=paper,planner_variant=paper"  # eq. 1 as the paper has it
# HIP beyond the fixed-phi sweep: campaign.yaml's condition names (stats.condition_name).
# Each ramp: campaign v4's (from the paper's phi*), v5's (from 0.25) and the shipped one.
HIP_VARIANTS = {
    ramp: f"adaptive φ ({ramp_start(ramp):g}, rising to {ramp_top(ramp):g} on unfamiliar scenes)"
    for ramp in dict.fromkeys((ADAPTIVE_PHI, adaptive_phi_condition(0.25), SHIPPED_HIP))
    if is_adaptive(ramp)
}
HIP_VARIANTS[PAPER_FORM] = f"eq. 1 as the paper writes it (φ = {DEFAULT_PHI:g})"
# The shipped HIP without the costmap's grass classifier: campaign v6's HIP, run again.
NO_GRASS = SHIPPED_HIP.replace(",adaptive_phi", ",costmap_variant=no_grass,adaptive_phi", 1)
# The conditions HIP is compared with pair by pair (all but itself).
COMPARED = {
    "learner": "Learner (φ = 0)",
    "hip,phi=0.25": "HIP φ = 0.25",
    "hip,phi=0.5": "HIP φ = 0.5",
    "hip": f"HIP φ = {DEFAULT_PHI:g} fixed",
    "hip,phi=0.9": "HIP φ = 0.9",
    **{name: f"HIP, {label}" for name, label in HIP_VARIANTS.items()},
    NO_GRASS: "HIP without the grass classifier (campaign v6's)",
    "costmap": "Costmap (φ = 1)",
    "straight": "Straight",
    "bc": "BC",
    "random": "Random",
    "oracle": "Oracle (paper's)",
    stats.STRONG_ORACLE: "Oracle + slopes",
}
# How an episode can fail, in code order: the navigator's failures but contact (the
# simulator's ground truth never ends an episode), then a record that raised.
FAILURES = [f for f in FAILURE_CODES if f not in ("none", "contact")] + ["error"]
# The families of paired tests that docs/RESULTS.md reads together, each corrected as a
# whole (Holm): (title, [(label, a, b)]), each test run in every benchmark world.
PARTS = (("Learner", "learner"), ("Costmap-only", "costmap"))


def families(hip: str) -> tuple:
    """FAMILIES with `hip` the condition called HIP."""
    return (
        ("HIP against its two parts", [(f"HIP / {n}", hip, c) for n, c in PARTS]),
        ("every interior φ against both parts",
         [(f"φ {phi:g} / {n}", fixed_phi_condition(phi), c)
          for phi in PHIS if 0 < phi < 1 for n, c in PARTS]),
        ("eq. 1 as the paper writes it against both parts",
         [(f"paper form / {n}", PAPER_FORM, c) for n, c in PARTS]),
    )  # fmt: skip


def _cell(e: dict | None) -> str:
    if not e:
        return "–"
    lo, hi = e["ci95"]
    return f"{e['successes']}/{e['n']} = {e['rate']:.2f} [{lo:.2f}, {hi:.2f}]"


def _norm(e: dict | None) -> str:
    return f"{e['normalised']:.2f}" if e and e.get("normalised") is not None else "–"


def _normaliser(summary: dict, world: str) -> str | None:
    return next((e["normaliser"] for e in summary.get(world, {}).values()), None)


def _ran(summary: dict, worlds: dict, name: str) -> bool:
    """Whether `name` has records in any of `worlds` (rows without any are left out)."""
    return any(name in summary.get(w, {}) for w in worlds)


def _mapped(hits: dict | None) -> str:
    if hits is None:
        return "not measured"  # no costmap: nothing was lethal to it
    return f"{hits['episodes']} of {hits['of']} ({hits['episodes'] / hits['of']:.0%})"


def _times(e: dict | None) -> str:
    if not e or e["time"] is None:
        return "–"
    return f"{e['time']:.1f} s, {e['path_length']:.1f} m ({e['successes']})"


def _adaptive_against_fixed(
    records: list[dict], summary: dict, worlds: dict, hip: str
) -> list[str]:
    """Adaptive phi should be at least as good as the best fixed phi: the paired
    test against every fixed phi, the best of them on their shared pairs marked (the
    ramp of `hip`, else the one from the paper's phi*)."""
    adaptive = hip if is_adaptive(hip) else ADAPTIVE_PHI
    if not any(adaptive in summary.get(w, {}) for w in worlds):
        return []
    title = f"### Adaptive φ (from {ramp_start(adaptive):g}) against each fixed φ on the same pairs"
    out = ["", title, ""]
    out += ["Pairs where only adaptive φ reached the goal / only the fixed φ did, and the "
            "sign test's p. (best): the fixed φ with the most successes on the pairs that "
            "every fixed φ and adaptive φ ran (chosen after the fact, which favours it).",
            ""]  # fmt: skip
    out += ["| fixed φ | " + " | ".join(worlds.values()) + " |", "|---" * (1 + len(worlds)) + "|"]
    best = {}
    for w in worlds:
        ran = [c for c in map(fixed_phi_condition, PHIS) if c in summary.get(w, {})]
        pairs, successes = stats.shared_successes(records, w, ran + [adaptive])
        top = max(successes[c] for c in ran) if ran and pairs else None
        best[w] = {c for c in ran if successes[c] == top}
    for phi in PHIS:
        cells = []
        for w in worlds:
            c = stats.paired(records, w, adaptive, fixed_phi_condition(phi))
            cell = f"{c['a_only']} / {c['b_only']} of {c['pairs']}, p = {c['p']:.2g}"
            mark = " (best)" if fixed_phi_condition(phi) in best[w] else ""
            cells += [cell + mark if c["pairs"] else "–"]
        out += [f"| {phi:g} | " + " | ".join(cells) + " |"]
    return out


def _families(records: list[dict], worlds: dict, hip: str) -> list[str]:
    """Each family of FAMILIES with every test's p and its Holm-adjusted p."""
    out = ["", "### Families of tests, corrected as a whole (Holm)", ""]
    out += ["Pairs where only the first reached the goal / only the second did, the sign "
            "test's p, and its p adjusted for the tests of its family (Holm's step-down): "
            "a test holds at 0.05 for its whole family when the adjusted p is below it.",
            ""]  # fmt: skip
    out += ["| family | test | world | pairs | p | adjusted p |", "|---|---|---|---|---|---|"]
    for title, tests in families(hip):
        found = {}
        for label, a, b in tests:
            for w, wname in worlds.items():
                c = stats.paired(records, w, a, b)
                if c["pairs"]:
                    found[(label, wname)] = c
        adjusted = stats.holm({k: c["p"] for k, c in found.items()})
        for (label, wname), c in found.items():
            out += [f"| {title} | {label} | {wname} | {c['a_only']} / {c['b_only']} "
                    f"| {c['p']:.2g} | {adjusted[(label, wname)]:.2g} |"]  # fmt: skip
    return out


def tables(records: list[dict], hip: str = SHIPPED_HIP) -> str:
    """The tables, with `hip` the condition called HIP (the shipped one by default)."""
    summary = stats.summarise(records)
    worlds = benchmark_worlds(records)
    names = labels(hip)
    ran = [m for m in methods(hip) if _ran(summary, worlds, m)]
    out = [f"Episodes in the results: {len(records)}.", ""]
    out += ["### Success by method", ""]
    out += ["| method | " + " | ".join(f"{w} (success [95% CI])" for w in worlds.values())
            + " | " + " | ".join(f"normalised, {w}" for w in worlds.values()) + " |"]  # fmt: skip
    out += ["|---" * (1 + 2 * len(worlds)) + "|"]
    for m in ran:
        cells = [_cell(summary.get(w, {}).get(m)) for w in worlds]
        norms = [_norm(summary.get(w, {}).get(m)) for w in worlds]
        out += [f"| {names[m]} | " + " | ".join(cells + norms) + " |"]
    out += [
        "",
        "Normalised: success over the success of "
        + "; ".join(
            f"{names[n]} ({wname})" if n else f"no oracle ({wname})"
            for n, wname in ((_normaliser(summary, w), wname) for w, wname in worlds.items())
        )
        + " (the strong oracle where it ran: it also knows the slopes it would capsize on).",
    ]
    out += ["", "### The φ sweep (HIP; φ = 0 is the Learner, φ = 1 Costmap)", ""]
    out += ["| φ | " + " | ".join(worlds.values()) + " |", "|---" * (1 + len(worlds)) + "|"]
    for phi in PHIS:
        name = fixed_phi_condition(phi)
        out += [f"| {phi:g} | " + " | ".join(_cell(summary.get(w, {}).get(name)) for w in worlds)
                + " |"]  # fmt: skip
    for name, label in HIP_VARIANTS.items():
        if not _ran(summary, worlds, name):
            continue
        out += [f"| {label} | " + " | ".join(_cell(summary.get(w, {}).get(name)) for w in worlds)
                + " |"]  # fmt: skip
    out += _adaptive_against_fixed(records, summary, worlds, hip)
    start = ramp_start(hip)
    shipped = (f"adaptive φ from {start:g} to {ramp_top(hip):g}" if is_adaptive(hip)
               else f"φ = {start:g}")  # fmt: skip
    heading = f"### HIP ({shipped}) against each condition on the same start/goal pairs"
    out += ["", heading, ""]
    out += ["Pairs where only HIP reached the goal / only the other did, and the exact sign "
            "test's two-sided p (small: the two differ beyond chance).", ""]  # fmt: skip
    out += ["| against | " + " | ".join(worlds.values()) + " |", "|---" * (1 + len(worlds)) + "|"]
    for name, label in COMPARED.items():
        if name == hip or not _ran(summary, worlds, name):
            continue
        cells = []
        for w in worlds:
            c = stats.paired(records, w, hip, name)
            cells += [f"{c['a_only']} / {c['b_only']} of {c['pairs']}, p = {c['p']:.2g}"
                      if c["pairs"] else "–"]  # fmt: skip
        out += [f"| {label} | " + " | ".join(cells) + " |"]
    out += _families(records, worlds, hip)
    out += ["", "### Time to goal (successful episodes: mean time, mean path length)", ""]
    out += ["| method | " + " | ".join(worlds.values()) + " |", "|---" * (1 + len(worlds)) + "|"]
    for m in ran:
        cells = [_times(summary.get(w, {}).get(m)) for w in worlds]
        out += [f"| {names[m]} | " + " | ".join(cells) + " |"]
    out += [
        "",
        "### Mapped collisions (episodes that touched a part lethal at the last replan)",
        "",
    ]
    out += ["Episodes with a contact with a rigid part that was lethal in the cost grid of "
            "the last replan before it. Methods that build no costmap (the Learner, Straight, "
            "the oracles) have nothing mapped to measure it against.", ""]  # fmt: skip
    out += ["| method | " + " | ".join(worlds.values()) + " |", "|---" * (1 + len(worlds)) + "|"]
    for m in ran:
        cells = [_mapped(stats.mapped_collisions(records, w, m)) for w in worlds]
        out += [f"| {names[m]} | " + " | ".join(cells) + " |"]
    out += ["", f"### The Learner's inputs ({next(iter(worlds.values()), '')})", ""]
    out += ["| input | success [95% CI] | normalised | paper (normalised) | time to goal |",
            "|---|---|---|---|---|"]  # fmt: skip
    entries = summary.get(next(iter(worlds), ""), {})
    for model, label in (
        ("dim_rgbd.pt", "RGB-D"),
        ("dim_rgb.pt", "RGB"),
        ("dim_depth.pt", "depth"),
    ):
        name = "learner" if model == "dim_rgbd.pt" else f"learner,model={model}"
        e = entries.get(name)
        out += [
            f"| {label} | {_cell(e)} | {_norm(e)} | {PAPER_ABLATION[model]:.2f} | {_times(e)} |"
        ]
    out += ["", "### The learner's unfamiliarity in HIP's episodes", ""]
    out += ["Per episode, the mean and the largest unfamiliarity over its replans "
            "(1 = the 95th percentile of the training frames).", ""]  # fmt: skip
    out += ["| world | episodes | median of the means | median of the largest "
            "| largest > 1 | largest > 2 |", "|---|---|---|---|---|---|"]  # fmt: skip
    for world, wname in worlds.items():
        episodes = stats.unfamiliarity(records, world, hip)
        if episodes:
            tops = [top for _, top in episodes]
            out += [f"| {wname} | {len(episodes)} "
                    f"| {statistics.median(mean for mean, _ in episodes):.2f} "
                    f"| {statistics.median(tops):.2f} | {sum(t > 1 for t in tops) / len(tops):.2f} "
                    f"| {sum(t > 2 for t in tops) / len(tops):.2f} |"]  # fmt: skip
    out += ["", "### How episodes failed (share of each method's episodes)", ""]
    for world, wname in worlds.items():
        out += [f"{wname}:", "", "| method | " + " | ".join(FAILURES) + " |",
                "|---" * (1 + len(FAILURES)) + "|"]  # fmt: skip
        for m in ran:
            e = summary.get(world, {}).get(m)
            if not e:
                continue
            out += [f"| {names[m]} | "
                    + " | ".join(f"{e['failures'].get(f, 0) / e['n']:.2f}" for f in FAILURES)
                    + " |"]  # fmt: skip
        out += [""]
    return "\n".join(out)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", type=Path, nargs="+")
    parser.add_argument("--doc", type=Path, default=Path("docs/RESULTS.md"))
    parser.add_argument("--images", type=Path, default=Path("docs/images"))
    parser.add_argument("--marker", default="tables", help="the <!-- NAME --> pair to fill")
    parser.add_argument("--prefix", default="results", help="figures: PREFIX_success.png, ...")
    parser.add_argument(
        "--worlds", nargs="+", help="only these worlds' records (one campaign file, two benchmarks)"
    )
    parser.add_argument(
        "--hip",
        default=SHIPPED_HIP,
        help=f"the condition called HIP (default {SHIPPED_HIP!r}, as hip_planner.yaml ships it;"
        " 'hip,adaptive_phi=1' for campaign_v4.jsonl and before)",
    )
    args = parser.parse_args(argv)
    records = read_records(*args.results)
    if args.worlds:
        unknown = sorted(set(args.worlds) - {r["world"] for r in records})
        if unknown:
            raise SystemExit(
                f"no records of the worlds {unknown} in {[str(p) for p in args.results]}"
            )
        records = [r for r in records if r["world"] in args.worlds]
    text = args.doc.read_text()
    start, end = f"<!-- {args.marker} -->", f"<!-- /{args.marker} -->"
    if start not in text or end not in text:
        raise SystemExit(f"{args.doc} lacks the {start} ... {end} markers")
    head, rest = text.split(start, 1)
    _, tail = rest.split(end, 1)
    args.doc.write_text(f"{head}{start}\n{tables(records, args.hip)}\n{end}{tail}")
    summary = stats.summarise(records)
    worlds = benchmark_worlds(records)
    success_bars(summary, args.images / f"{args.prefix}_success.png", worlds, args.hip)
    phi_sweep(summary, args.images / f"{args.prefix}_phi.png", worlds, args.hip)
    images = args.images / f"{args.prefix}_unfamiliarity.png"
    unfamiliarity_histogram(records, images, worlds, args.hip)
    print(f"{args.doc}: {len(records)} episodes")


if __name__ == "__main__":
    main()
