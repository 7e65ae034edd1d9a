#!/usr/bin/env python3
"""make bench-episode: where a dense campaign episode spends its time, stage by stage.

Writes bench/results/episode_profile.json. Runs a fixed set of dense development
episodes (layouts 50-59, never evaluation layouts) of HIP, the Learner, Costmap-only
and the oracle in one process under cProfile, with the campaign workers' settings
(single-threaded BLAS and torch), after one unprofiled warm-up episode, and adds up
each stage's time: seconds, share of the episodes' wall time, calls and
milliseconds per call. `other` is what no stage names (the episode loop itself,
numpy, bindings). The next bottleneck is the stage at the top.
"""

from __future__ import annotations

import argparse
import cProfile
import json
import os
import pstats
import time
from pathlib import Path

from timing import measured_at

from hip_eval.threads import SINGLE_THREADED

os.environ.update(SINGLE_THREADED)  # as the campaign's workers, before numpy and torch start

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "bench" / "results" / "episode_profile.json"
WORLDS = ("in_distribution", "out_of_distribution")
METHODS = ("hip", "learner", "costmap", "oracle")
EPISODES = ((52, 21), (55, 53), (58, 84))  # (development layout, seed) pairs

# stage: (substring of the profiled function's name, time taken: "own" or "cumulative").
# Built-in methods of the C++ bindings count their own time (callbacks into Python are
# timed as the Python functions they are); the model's calls count with their callees.
STAGES = {
    "costmap_insert_scan": ("hip_costmap._core.insert_scan", "own"),
    "costmap_update_grid": ("hip_costmap._core.update_grid", "own"),
    "costmap_lookups": ("hip_costmap._core.costs", "own"),
    "lethal_cells": ("hip_planner._core.lethal_cells", "own"),
    "navigator_update": ("hip_planner._core.update", "own"),
    "model_score": ("inference.py:score", "cumulative"),
    "model_unfamiliarity": ("inference.py:unfamiliarity", "cumulative"),
    "sim_step": ("husky_sim._core.step", "own"),
    "sim_lidar": ("husky_sim._core.lidar", "own"),
    "sim_camera": ("husky_sim._core.camera", "own"),
    "sim_rigid_clearance": ("husky_sim._core.rigid_clearance", "own"),
    "start_and_goal": ("episode.py:start_and_goal", "cumulative"),
    "numpy_inv": ("linalg.py:inv", "cumulative"),
}


def _name(key: tuple) -> str:
    filename, line, function = key
    if filename == "~":
        return function
    return f"{Path(filename).name}:{function}"


def stage_times(stats: pstats.Stats) -> dict[str, dict]:
    out = {}
    for stage, (pattern, kind) in STAGES.items():
        seconds, calls = 0.0, 0
        for key, (_, ncalls, own, cumulative, _) in stats.stats.items():
            if pattern in _name(key):
                seconds += own if kind == "own" else cumulative
                calls += ncalls
        out[stage] = {"seconds": seconds, "calls": calls}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    from hip_eval.episode import EpisodeSpec, run_episode
    from hip_planner import DEFAULT_PHI, DEFAULT_PHI_UNFAMILIAR

    run_episode(EpisodeSpec("in_distribution", 50, 0, "hip", time_limit=5.0))  # warm-up: loads
    # HIP at the paper's phi*, its ramp to 0.95: the workload bench/results/episode_profile.json
    # measured (hip_planner.yaml's phi and phi_unfamiliar have changed since)
    specs = [EpisodeSpec(w, layout, seed, m, phi=DEFAULT_PHI,
                         phi_unfamiliar=DEFAULT_PHI_UNFAMILIAR)
             for layout, seed in EPISODES for w in WORLDS for m in METHODS]  # fmt: skip
    profile = cProfile.Profile()
    records, wall = [], 0.0
    for spec in specs:
        start = time.perf_counter()
        profile.enable()
        records.append(run_episode(spec))
        profile.disable()
        wall += time.perf_counter() - start
    stats = pstats.Stats(profile)
    stages = stage_times(stats)
    stages["other"] = {"seconds": wall - sum(s["seconds"] for s in stages.values()), "calls": 0}
    for s in stages.values():
        s["share"] = round(s["seconds"] / wall, 4)
        s["ms_per_call"] = round(1e3 * s["seconds"] / s["calls"], 3) if s["calls"] else None
        s["seconds"] = round(s["seconds"], 3)
    by_method = {}
    for m in METHODS:
        mine = [r for r in records if r["method"] == m]
        by_method[m] = {
            "episodes": len(mine),
            "wall_s_per_episode": round(sum(r["wall_s"] for r in mine) / len(mine), 2),
            "simulated_s_per_episode": round(sum(r["time"] for r in mine) / len(mine), 1),
        }
    result = {
        "what": "cProfile of dense development episodes in one process, by stage",
        "commit": measured_at(),
        "episodes": [[s.world, s.layout, s.seed, s.method] for s in specs],
        "wall_s": round(wall, 2),
        "simulated_s": round(sum(r["time"] for r in records), 1),
        "stages": dict(sorted(stages.items(), key=lambda kv: -kv[1]["seconds"])),
        "by_method": by_method,
        "note": "profiled times run slower than unprofiled ones (cProfile's overhead on "
        "every Python call); the shares are what to compare",
        "command": "make bench-episode",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps({k: result[k] for k in ("commit", "wall_s", "simulated_s")}))
    for name, s in result["stages"].items():
        print(f"{name:22s} {s['seconds']:8.2f} s  {100 * s['share']:5.1f} %  {s['ms_per_call']}")


if __name__ == "__main__":
    main()
