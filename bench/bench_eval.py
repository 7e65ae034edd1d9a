#!/usr/bin/env python3
"""make bench-eval: how fast the evaluation harness runs episodes on this machine.

Writes bench/results/eval.json. Runs the campaign file's first EPISODES episodes of
every world and condition (the mix of the whole campaign: every method, the phi
sweep, the ablation) with the default worker count, into a scratch file, and
extrapolates to the whole campaign.

- episodes_per_hour: measured over the sample, default workers (one per core)
- campaign_hours: the campaign file's episodes / episodes_per_hour (target <= 3)
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

from timing import measured_at

from hip_eval import campaign

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "catkin_ws/src/hip_eval/config/campaign.yaml"
EPISODES = 2  # per world and condition


def main() -> None:
    workers = os.cpu_count() or 1
    sample = campaign.from_config(CONFIG, EPISODES)
    total = len(campaign.from_config(CONFIG))
    with tempfile.TemporaryDirectory() as scratch:
        out = Path(scratch) / "sample.jsonl"
        run = campaign.run(sample, out, workers=workers, progress=False)
        records = [json.loads(line) for line in out.read_text().splitlines()]
    errors = [r for r in records if r["outcome"] == "error"]
    result = {
        "episodes_per_hour": run["episodes_per_hour"],
        "campaign_episodes": total,
        "campaign_hours": round(total / run["episodes_per_hour"], 2),
        "target": {"campaign_hours": "<= 3"},
        "sample_episodes": len(sample),
        "sample_seconds": run["seconds"],
        "mean_simulated_s": round(sum(r["time"] for r in records) / len(records), 1),
        "errors": len(errors),
        "workers": workers,
        "commit": measured_at(),
        "command": "make bench-eval",
    }
    path = ROOT / "bench" / "results" / "eval.json"
    path.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
