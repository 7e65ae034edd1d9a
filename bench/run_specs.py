#!/usr/bin/env python3
"""Runs a JSON list of episode specs with the campaign's local workers and writes the
records as JSONL: `run_specs.py SPECS.json OUT.jsonl WORKERS TREE`, refusing to run
when the hip_eval on the path is not the one of TREE. bench_eval.py runs it
under each tree it compares (the hip_eval on the path is that tree's), so it uses only
what every compared commit has: EpisodeSpec and campaign._local."""

import json
import sys
from pathlib import Path

from hip_eval import campaign
from hip_eval.episode import EpisodeSpec


def main() -> None:
    tree = Path(sys.argv[4]).resolve()
    if tree not in Path(campaign.__file__).resolve().parents:
        sys.exit(f"run_specs: hip_eval comes from {campaign.__file__}, not from {tree}")
    specs = [EpisodeSpec(**s) for s in json.loads(Path(sys.argv[1]).read_text())]
    with Path(sys.argv[2]).open("w") as out:
        for record in campaign._local(specs, int(sys.argv[3])):
            out.write(json.dumps(record) + "\n")


if __name__ == "__main__":
    main()
