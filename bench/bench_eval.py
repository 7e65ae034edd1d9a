#!/usr/bin/env python3
"""make bench-eval: what the dense campaign costs on this machine, against a baseline.

Writes bench/results/eval.json. Draws a seeded sample of the campaign file's records
(docs/results/campaign.jsonl): SEEDS episode seeds, one from each equal stretch of
the campaign's seeds, with every world and condition of the campaign at each, so every
group, world and method comes in proportion and the episodes run seed by seed as the
campaign's do. The sample runs twice in this one invocation, with one worker per core
each time: by the code as it is, and by the baseline commit (BASELINE, built once in a
git worktree under build/ and reused), so that the ratio holds on any machine. Both
runs' records are compared with the campaign's (the replay result).

- campaign_hours: the campaign's episodes at the sample's wall time per episode (target <= 3)
- speedup_vs_baseline: the baseline's wall time for the sample / the code's (target >= 3)
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import tempfile
import time
from dataclasses import asdict
from pathlib import Path

from timing import measured_at, without_workspace

ROOT = Path(__file__).resolve().parents[1]
RECORDS = ROOT / "docs" / "results" / "campaign.jsonl"
BASELINE = "ae63901"  # the code that recorded the dense campaign, whose speed this measures against
WORKTREE = ROOT / "build" / f"baseline-{BASELINE}"
SEEDS = 3  # 3 seeds x 36 conditions = 108 episodes
RUNNER = Path(__file__).with_name("run_specs.py")


def sample(records: list[dict], seeds: int, seed: int) -> list[dict]:
    """Every record of `seeds` episode seeds, one drawn (seeded) from each equal stretch
    of the file's seeds, in the campaign's order (seed by seed)."""
    all_seeds = sorted({r["seed"] for r in records})
    stretch = len(all_seeds) / seeds
    rng = random.Random(seed)
    chosen = [all_seeds[int(k * stretch) + rng.randrange(int(stretch))] for k in range(seeds)]
    return sorted((r for r in records if r["seed"] in chosen), key=lambda r: r["seed"])


def clean_env() -> dict:
    """This environment without the workspace this bench runs in (a tree's tools/run.sh
    sources its own), with this repository's venv (the baseline has the same packages)."""
    return {**without_workspace(os.environ), "HIP_VENV": str(ROOT / ".venv")}


def baseline_tree() -> Path:
    """A worktree of BASELINE with its catkin workspace built (the first time only)."""
    if not (WORKTREE / "catkin_ws" / "devel" / "setup.bash").exists():
        if not WORKTREE.exists():
            subprocess.run(["git", "worktree", "add", "--detach", str(WORKTREE), BASELINE],
                           cwd=ROOT, check=True)  # fmt: skip
        print(f"[bench-eval] building {BASELINE} in {WORKTREE} (once)", flush=True)
        subprocess.run([str(WORKTREE / "tools" / "build.sh")], cwd=WORKTREE, env=clean_env(),
                       check=True)  # fmt: skip
    return WORKTREE


def run(tree: Path, specs: list[dict], workers: int) -> tuple[float, list[dict]]:
    """(wall seconds, records) of the specs run by the hip_eval of `tree`."""
    with tempfile.TemporaryDirectory() as scratch:
        spec_file, out = Path(scratch) / "specs.json", Path(scratch) / "records.jsonl"
        spec_file.write_text(json.dumps(specs))
        start = time.perf_counter()
        command = [str(tree / "tools" / "run.sh"), "python", str(RUNNER), str(spec_file),
                   str(out), str(workers), str(tree)]  # fmt: skip
        subprocess.run(command, env=clean_env(), check=True)
        seconds = time.perf_counter() - start
        return seconds, [json.loads(line) for line in out.read_text().splitlines()]


def compare(recorded: list[dict], rerun: list[dict], replayed: list[str]):
    """How many reruns end as their recorded episode in every replayed field."""
    from hip_eval import campaign

    def key(record: dict) -> tuple:
        return campaign.key_of(asdict(campaign.spec_of(record)))

    by_key = {key(r): r for r in recorded}
    differ = []
    for r in rerun:
        old = by_key[key(r)]
        changed = {k: (old.get(k), r.get(k)) for k in replayed if old.get(k) != r.get(k)}
        if changed:
            differ.append({"spec": {k: r.get(k) for k in campaign.SPEC_KEYS}, "changed": changed})
    return {"replayed": len(rerun), "identical": len(rerun) - len(differ), "differ": differ}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=SEEDS)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "eval.json")
    args = parser.parse_args()
    from hip_eval import campaign

    records = campaign.read_records(RECORDS)
    drawn = sample(records, args.seeds, args.seed)
    # The baseline's specs as recorded (its hip_planner.yaml ran them so); this code's
    # with the YAML defaults that changed since stated (campaign.spec_of).
    specs = [{k: r[k] for k in campaign.SPEC_KEYS if k in r} for r in drawn]
    this_code = [asdict(campaign.spec_of(r)) for r in drawn]
    baseline = baseline_tree()
    print(f"[bench-eval] {len(specs)} episodes, this code", flush=True)
    seconds, rerun = run(ROOT, this_code, args.workers)
    print(f"[bench-eval] {seconds:.0f} s; the same by {BASELINE}", flush=True)
    baseline_seconds, baseline_rerun = run(baseline, specs, args.workers)
    per_hour = 3600 * len(specs) / seconds
    baseline_per_hour = 3600 * len(specs) / baseline_seconds
    result = {
        "campaign_episodes": len(records),
        "campaign_hours": round(len(records) / per_hour, 2),
        "baseline": BASELINE,
        "baseline_campaign_hours": round(len(records) / baseline_per_hour, 2),
        "speedup_vs_baseline": round(baseline_seconds / seconds, 2),
        "episodes_per_hour": round(per_hour, 1),
        "baseline_episodes_per_hour": round(baseline_per_hour, 1),
        "sample_episodes": len(specs),
        "sample_seeds": sorted({s["seed"] for s in specs}),
        "sample_seconds": round(seconds, 1),
        "baseline_sample_seconds": round(baseline_seconds, 1),
        "mean_simulated_s": round(sum(r["time"] for r in rerun) / len(rerun), 1),
        "errors": sum(r["outcome"] == "error" for r in rerun),
        "replay": compare(drawn, rerun, campaign.REPLAYED),
        "baseline_replay": compare(drawn, baseline_rerun, campaign.REPLAYED),
        "target": {"campaign_hours": "<= 3", "speedup_vs_baseline": ">= 3"},
        "workers": args.workers,
        "commit": measured_at(),
        "command": "make bench-eval",
    }
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps({k: v for k, v in result.items() if "replay" not in k}))
    print("replay:", {k: result["replay"][k] for k in ("replayed", "identical")})


if __name__ == "__main__":
    main()
