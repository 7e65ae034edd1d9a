"""Two runs of one campaign, condition by condition: what changed between them.

    tools/run.sh python bench/campaign_diff.py docs/results/campaign_v2.jsonl \
        docs/results/campaign_v3.jsonl

For every world and condition that both files ran: goals in each, the start/goal pairs
only the first / only the second reached with the exact sign test's p, and the
episodes with a mapped collision in each. Conditions are named as `hip_eval summary`
names them ('hip,adaptive_phi=1' is the shipped HIP, 'hip' fixed phi 0.75).
`--same A B` (repeatable) compares the first file's condition A with the second's B, for
a configuration that runs under another name in one of them (a variant since shipped).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from hip_eval.campaign import read_records
from hip_eval.stats import _outcomes, mapped_collisions, sign_test


def collisions(records: list[dict], world: str, condition: str) -> str:
    hits = mapped_collisions(records, world, condition)
    return f"{hits['episodes']} of {hits['of']}" if hits else "-"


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
          "mapped-collision episodes (first; second)")  # fmt: skip
    for world in sorted({r["world"] for r in a} & {r["world"] for r in b}):
        in_a, in_b = _outcomes(a, world), _outcomes(b, world)
        pairs = [(c, c) for c in sorted(in_a.keys() & in_b.keys())]
        pairs += [(x, y) for x, y in args.same if x in in_a and y in in_b]
        for name_a, condition in pairs:
            first, second = in_a[name_a], in_b[condition]
            shared = first.keys() & second.keys()
            only_a = sum(first[k] and not second[k] for k in shared)
            only_b = sum(second[k] and not first[k] for k in shared)
            goals = f"{sum(first[k] for k in shared):>4}/{sum(second[k] for k in shared):<4}"
            name = condition if name_a == condition else f"{name_a} / {condition}"
            print(f"{world:24} {name:48} {goals} {only_a:>5} / {only_b:<5} "
                  f"{sign_test(only_a, only_b):8.2g}  {collisions(a, world, name_a)}; "
                  f"{collisions(b, world, condition)}")  # fmt: skip


if __name__ == "__main__":
    main()
