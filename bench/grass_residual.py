#!/usr/bin/env python3
"""What the grass classifier leaves lethal that a grid telling grass from rigid parts would
not, and what it frees that lies at a rigid part, by distance from the robot.

    tools/run.sh python bench/grass_residual.py [--episodes 20] \
        [--variant grass_classifier+grass_threshold_95] \
        [--summary bench/results/grass_residual.json]

Drives HIP with the costmap variant on the development layouts (50-59 only) of each world
and, at every third replan, counts the grid's cells by their distance from the robot:
- lethal: lethal in the grid HIP planned on;
- lethal, clear of rigid parts: of those, the cells the privileged grid (hip_eval.privileged:
  farther than LETHAL_MARGIN from every rigid part and from ground steeper than the costmap's
  max_slope) would have cleared, what the classifier left;
- freed, clear of rigid parts: cells the classifier took out of the obstacle layer farther
  than LETHAL_MARGIN from a rigid part (grass, rightly freed);
- freed at a rigid part: taken out within LETHAL_MARGIN of one (wrongly freed).
Means a replan. The simulator's truth only scores; it never enters the grid.
"""

from __future__ import annotations

import argparse
import multiprocessing
import sys

import numpy as np
from timing import measured_at, report

from hip_eval import campaign
from hip_eval.privileged import LETHAL_MARGIN

BINS = [0.0, 2.0, 3.5, 8.0, 15.0, 100.0]  # m from the robot
WORLDS = ["in_distribution", "out_of_distribution"]
KINDS = ("lethal", "lethal, clear of rigid parts", "freed, clear of rigid parts",
         "freed at a rigid part")  # fmt: skip


def run_world(world: str, variant: str, episodes: int) -> dict:
    from hip_costmap import LETHAL_COST
    from hip_eval.episode import costmap_params, run_episode
    from hip_learner.frames import to_world_frame
    from husky_sim.clearance import ClearanceMap

    condition = f"hip,phi=0.25,costmap_variant={variant}"
    specs = campaign.episodes([world], [condition], episodes, first_layout=50,
                              per_layout=max(1, episodes // 10))  # fmt: skip
    assert all(50 <= s.layout <= 59 for s in specs), "development layouts only"
    max_slope = float(costmap_params(variant).get("max_slope", 0.0))
    counts = {k: np.zeros(len(BINS) - 1) for k in KINDS}
    replans = 0
    for spec in specs:
        state = {"replan": 0, "clearance": None}

        def on_replan(ctx, state=state):
            nonlocal replans
            state["replan"] += 1
            m = ctx["costmap"]
            raw, freed = np.asarray(m.raw()), np.asarray(m.passable())
            if state["replan"] % 3 or (raw == 255).all():
                return False  # not this one, or before the grid's first update
            if state["clearance"] is None:
                state["clearance"] = ClearanceMap(ctx["sim"], max_slope_deg=max_slope)
            s = ctx["sim"].state()

            def by_range(mask):
                rows, cols = np.nonzero(mask)
                odom = np.asarray(m.origin)[:2] + m.resolution * (np.stack([cols, rows], 1) + 0.5)
                xy = to_world_frame(odom, ctx["map_from_odom"])
                d = np.hypot(xy[:, 0] - s.x, xy[:, 1] - s.y)
                return d, state["clearance"].clearance(xy) > LETHAL_MARGIN

            d, clear = by_range(raw == LETHAL_COST)
            counts["lethal"] += np.histogram(d, BINS)[0]
            counts["lethal, clear of rigid parts"] += np.histogram(d[clear], BINS)[0]
            d, clear = by_range(freed > 0)
            counts["freed, clear of rigid parts"] += np.histogram(d[clear], BINS)[0]
            counts["freed at a rigid part"] += np.histogram(d[~clear], BINS)[0]
            replans += 1
            return False

        record = run_episode(spec, on_replan=on_replan)
        print(world, spec.layout, spec.seed, record["outcome"], flush=True)
    return {"episodes": len(specs), "replans": replans,
            "cells_a_replan": {k: [round(float(c) / max(replans, 1), 1) for c in v]
                               for k, v in counts.items()}}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variant", default="grass_classifier+grass_threshold_95")
    parser.add_argument("--episodes", type=int, default=20, help="per world")
    parser.add_argument("--worlds", nargs="+", default=WORLDS)
    parser.add_argument("--summary", default=None, help="e.g. bench/results/grass_residual.json")
    args = parser.parse_args()
    with multiprocessing.get_context("spawn").Pool(len(args.worlds)) as pool:
        jobs = {w: pool.apply_async(run_world, (w, args.variant, args.episodes))
                for w in args.worlds}  # fmt: skip
        worlds = {w: job.get() for w, job in jobs.items()}
    report({"what": "cells the grass classifier leaves lethal or frees, by distance from "
                    "the robot, against the simulator's rigid parts (bench/grass_residual.py)",
            "costmap_variant": args.variant, "layouts": "50-59 (development)",
            "range_bins_m": BINS, "lethal_margin_m": LETHAL_MARGIN, "worlds": worlds,
            "commit": measured_at(),
            "command": " ".join(["tools/run.sh python bench/grass_residual.py", *sys.argv[1:]])},
           args.summary)  # fmt: skip


if __name__ == "__main__":
    main()
