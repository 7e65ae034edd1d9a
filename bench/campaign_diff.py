"""Two runs of one campaign, condition by condition: what changed between them.

    tools/run.sh python bench/campaign_diff.py docs/results/campaign_v2.jsonl \
        docs/results/campaign_v3.jsonl

For every world and condition that both files ran: goals in each, the start/goal pairs
only the first / only the second reached with the exact sign test's p, and the
episodes with a mapped collision in each. Conditions are named as `hip_eval summary`
names them ('hip,adaptive_phi=1' is the shipped HIP, 'hip' fixed phi 0.75).
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

from hip_eval.stats import condition_name, sign_test


def load(path: Path) -> dict:
    """(world, condition) -> {(layout, seed): record}."""
    runs: dict = defaultdict(dict)
    with path.open() as f:
        for line in f:
            if line.strip():
                r = json.loads(line)
                runs[(r["world"], condition_name(r))][(r.get("layout"), r.get("seed"))] = r
    return runs


def collided(r: dict) -> bool:
    return bool(r.get("mapped_collisions"))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("first", type=Path)
    parser.add_argument("second", type=Path)
    args = parser.parse_args(argv)
    a, b = load(args.first), load(args.second)
    print(f"{'world':24} {'condition':48} {'goals':>9}  only first/second   p  "
          "mapped-collision episodes")  # fmt: skip
    for key in sorted(a.keys() & b.keys()):
        shared = a[key].keys() & b[key].keys()
        first = sum(bool(a[key][k]["success"]) for k in shared)
        second = sum(bool(b[key][k]["success"]) for k in shared)
        only_a = sum(a[key][k]["success"] and not b[key][k]["success"] for k in shared)
        only_b = sum(b[key][k]["success"] and not a[key][k]["success"] for k in shared)
        hits_a = sum(collided(a[key][k]) for k in shared)
        hits_b = sum(collided(b[key][k]) for k in shared)
        world, condition = key
        p = sign_test(only_a, only_b)
        print(f"{world:24} {condition:48} {first:>4}/{second:<4} {only_a:>5} / {only_b:<5} "
              f"{p:8.2g}  {hits_a} / {hits_b} of {len(shared)}")  # fmt: skip


if __name__ == "__main__":
    main()
