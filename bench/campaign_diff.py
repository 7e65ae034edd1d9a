"""Two runs of one campaign, condition by condition: what changed between them.

    tools/run.sh python bench/campaign_diff.py docs/results/campaign_v2.jsonl \
        docs/results/campaign_v3.jsonl

For every world and condition that both files ran, on the start/goal pairs both ran:
goals in each, the pairs only the first / only the second reached with the exact sign
test's p; then the episodes with a mapped collision in each, the pairs with one only in
the first / only in the second and p; trapped in each; episodes with a recovery attempt
in each; and the pairs the second reached where the first was trapped within the
trapped heuristic's first window (10 s). Conditions are named as `hip_eval summary`
names them ('hip,adaptive_phi=1' is the shipped HIP, 'hip' fixed phi 0.75).
`--same A B` (repeatable) compares the first file's condition A with the second's B, for
a configuration that runs under another name in one of them (a variant since shipped).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from hip_eval.campaign import read_records
from hip_eval.stats import condition_name, sign_test

TRAPPED_WINDOW = 10.0  # s: the trapped heuristic's (3 m in 10 s)


def by_pair(records: list[dict], world: str) -> dict:
    """condition -> {(layout, seed): record} in `world`."""
    out: dict = {}
    for r in records:
        if r["world"] == world:
            out.setdefault(condition_name(r), {})[(r.get("layout"), r.get("seed"))] = r
    return out


def mapped(r: dict) -> bool | None:
    return None if r.get("mapped_collisions") is None else r["mapped_collisions"] > 0


def compare(first: dict, second: dict) -> str:
    """The line of one condition pair (records by start/goal pair)."""
    shared = sorted(first.keys() & second.keys())
    a, b = [first[k] for k in shared], [second[k] for k in shared]
    only_a = sum(x["success"] and not y["success"] for x, y in zip(a, b, strict=True))
    only_b = sum(y["success"] and not x["success"] for x, y in zip(a, b, strict=True))
    line = (f"{sum(x['success'] for x in a):>4}/{sum(y['success'] for y in b):<4} "
            f"{only_a:>5} / {only_b:<5} {sign_test(only_a, only_b):8.2g}")  # fmt: skip
    if all(mapped(x) is not None for x in a + b):
        hit_a = sum(mapped(x) and not mapped(y) for x, y in zip(a, b, strict=True))
        hit_b = sum(mapped(y) and not mapped(x) for x, y in zip(a, b, strict=True))
        line += (f"  mapped {sum(map(mapped, a))}/{sum(map(mapped, b))} "
                 f"({hit_a} / {hit_b}, p = {sign_test(hit_a, hit_b):.2g})")  # fmt: skip
    else:
        line += "  mapped -"
    trapped = [sum(r["failure"] == "trapped" for r in rs) for rs in (a, b)]
    recovered = [sum((r.get("recoveries") or 0) > 0 for r in rs) for rs in (a, b)]
    early = sum(x["failure"] == "trapped" and x["time"] <= TRAPPED_WINDOW and y["success"]
                for x, y in zip(a, b, strict=True))  # fmt: skip
    return (
        line + f"  trapped {trapped[0]}/{trapped[1]}  recovering {recovered[0]}/"
        f"{recovered[1]}  trapped by {TRAPPED_WINDOW:g} s where the second reached {early}"
    )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("first", type=Path)
    parser.add_argument("second", type=Path)
    parser.add_argument(
        "--same", action="append", nargs=2, default=[], metavar=("A", "B"),
        help="the first file's condition A is the second's B",
    )  # fmt: skip
    args = parser.parse_args(argv)
    a, b = read_records(args.first), read_records(args.second)
    print(f"{'world':24} {'condition':48} {'goals':>9}  only first/second   p  "
          "then mapped-collision episodes, trapped, recovering (first/second)")  # fmt: skip
    for world in sorted({r["world"] for r in a} & {r["world"] for r in b}):
        in_a, in_b = by_pair(a, world), by_pair(b, world)
        pairs = [(c, c) for c in sorted(in_a.keys() & in_b.keys())]
        pairs += [(x, y) for x, y in args.same if x in in_a and y in in_b]
        for name_a, condition in pairs:
            name = condition if name_a == condition else f"{name_a} / {condition}"
            print(f"{world:24} {name:48} {compare(in_a[name_a], in_b[condition])}")


if __name__ == "__main__":
    main()
