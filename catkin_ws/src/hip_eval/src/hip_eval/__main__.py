"""python -m hip_eval {run,campaign,replay,summary} --help"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
from pathlib import Path

from hip_eval import campaign, stats


def main(argv: list[str] | None = None) -> int | None:
    parser = argparse.ArgumentParser(prog="python -m hip_eval", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run seeded episodes (resumable), append to a JSONL file")
    run.add_argument("--worlds", nargs="+", default=["in_distribution"])
    run.add_argument(
        "--conditions", nargs="+", default=["hip"], help="method[,key=value...], e.g. hip,phi=0.5"
    )
    run.add_argument("--episodes", type=int, default=10, help="per world and condition")
    run.add_argument("--first-seed", type=int, default=0)
    run.add_argument("--first-layout", type=int, default=100, help="evaluation layouts: >= 100")
    run.add_argument("--per-layout", type=int, default=10, help="episodes per layout")
    run.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    run.add_argument("--ray-address", help="run the episodes on this Ray cluster instead")
    run.add_argument("--out", type=Path, required=True, help="results file (JSONL)")
    camp = sub.add_parser("campaign", help="run a campaign file (resumable)")
    camp.add_argument("config", type=Path, help="e.g. hip_eval/config/campaign.yaml")
    camp.add_argument("--out", type=Path, required=True, help="results file (JSONL)")
    camp.add_argument("--episodes", type=int, help="at most this many per world and condition")
    camp.add_argument(
        "--groups", type=int, nargs="+", help="only these groups of the file (1 = the first)"
    )
    camp.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    camp.add_argument("--ray-address", help="run the episodes on this Ray cluster instead")
    camp.add_argument(
        "--reuse",
        type=Path,
        nargs="+",
        default=[],
        help="earlier results files: their episodes of this campaign's specs are taken as "
        "they ran, not run again (only for conditions the code change leaves as they were; "
        "check them with `replay`)",
    )
    camp.add_argument(
        "--reuse-conditions",
        nargs="+",
        help="take from --reuse only the episodes of these conditions (as the campaign file "
        "writes them): the ones the change leaves as they were",
    )
    rep = sub.add_parser("replay", help="rerun a seeded sample of recorded episodes, compare")
    rep.add_argument("results", type=Path)
    rep.add_argument("--sample", type=int, default=20)
    rep.add_argument("--seed", type=int, default=0)
    rep.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    summary = sub.add_parser("summary", help="success rates, Wilson intervals, normalised")
    summary.add_argument("results", type=Path, nargs="+")
    summary.add_argument(
        "--against",
        help="a condition: every other one is compared with it on the pairs both ran "
        "(only one / only the other succeeded, exact sign test)",
    )
    args = parser.parse_args(argv)
    # Reading a results file skips one that is absent (a campaign about to start);
    # a file to replay or summarise must be there.
    if args.command in ("replay", "summary"):
        for path in args.results if isinstance(args.results, list) else [args.results]:
            if not Path(path).is_file():
                parser.error(f"{path}: no such results file")

    if args.command == "run":
        specs = campaign.episodes(
            args.worlds,
            args.conditions,
            args.episodes,
            args.first_seed,
            args.first_layout,
            args.per_layout,
        )
        print(json.dumps(campaign.run(specs, args.out, args.workers, args.ray_address)))
    elif args.command == "campaign":
        try:
            specs = campaign.from_config(args.config, args.episodes, args.groups)
        except ValueError as error:
            parser.error(str(error))
        for path in args.reuse:
            if not path.is_file():
                parser.error(f"{path}: no such results file to reuse")
        if args.reuse:
            taken = campaign.carry_over(specs, args.out, args.reuse, args.reuse_conditions)
            print(f"{taken} episodes taken from {', '.join(map(str, args.reuse))}")
        print(json.dumps(campaign.run(specs, args.out, args.workers, args.ray_address)))
    elif args.command == "replay":
        result = campaign.replay(
            campaign.read_records(args.results), args.sample, args.seed, args.workers
        )
        print(json.dumps(result, indent=1))
        return 0 if not result["differ"] else 1
    else:
        records = campaign.read_records(*args.results)
        for world, conditions in stats.summarise(records).items():
            print(world)
            for name, e in sorted(conditions.items()):
                lo, hi = e["ci95"]
                norm = f"{e['normalised']:.2f}" if e["normalised"] is not None else "-"
                print(
                    f"  {name:32s} {e['successes']:4d}/{e['n']:<4d} {e['rate']:.2f} "
                    f"[{lo:.2f}, {hi:.2f}]  normalised {norm}  {e['failures']}"
                )
                hits = stats.mapped_collisions(records, world, name)
                if hits:
                    print(f"  {'':32s} mapped collisions in {hits['episodes']} of "
                          f"{hits['of']} episodes ({hits['mapped']} of {hits['contacts']} "
                          f"contacts); stuck against one {hits['stuck_on_mapped']}; "
                          f"trapped after one {hits['trapped_after_one']} of "
                          f"{hits['trapped']}")  # fmt: skip
                u = stats.unfamiliarity(records, world, name)
                if u:
                    median = statistics.median(m for m, _ in u)
                    print(f"  {'':32s} median per-episode mean unfamiliarity {median:.2f} "
                          f"({len(u)} episodes)")  # fmt: skip
            if args.against in conditions:
                for name in sorted(set(conditions) - {args.against}):
                    c = stats.paired(records, world, name, args.against)
                    print(f"  {name} / {args.against}: {c['a_only']} / {c['b_only']} of "
                          f"{c['pairs']} pairs, p = {c['p']:.2g}")  # fmt: skip


if __name__ == "__main__":
    sys.exit(main())
