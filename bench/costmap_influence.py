#!/usr/bin/env python3
"""How often the costmap term changes HIP's choice (the φ sweep's flatness, measured).

Writes bench/results/costmap_influence.json. Six HIP episodes on development layouts
50-52 in the sparse campaign's form (the paper's planner, planner_variant=paper, and its
costmap, costmap_variant=paper) with each costmap normalisation: the paper's formula
(grid_softmax: 1, the paper variant's) and its stated intent (alpha_per_cell over the
paper variant). At every replan with the learner: the dearest
trajectory's costmap sum, whether any trajectory's exceeds 0.1, whether the chosen
trajectory differs from the Learner-only argmin (directive + learned), and the spread
of 0.25 x learned among the trajectories inside the directive region.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from timing import measured_at

from hip_eval.episode import EpisodeSpec, run_episode

ROOT = Path(__file__).resolve().parents[1]


def measure(costmap_variant: str) -> dict:
    rows = []

    def grab(ctx):
        costs, index = ctx["navigator"].last_costs()
        if len(costs) and np.isfinite(costs[:, 1]).all():
            d, learned, c = costs[:, 0], costs[:, 1], costs[:, 2]
            inside = 0.25 * learned[d == 0]
            rows.append((c.max(), (c > 0.1).any(), index != np.argmin(d + learned),
                         np.ptp(inside) if len(inside) else 0.0))  # fmt: skip
        return False

    for seed in range(6):
        spec = EpisodeSpec(
            # phi 0.75, which the learned term's weight 0.25 above assumes
            "in_distribution_sparse",
            50 + seed // 2,
            seed,
            "hip",
            phi=0.75,
            planner_variant="paper",  # fixed phi, as in the sparse campaign
            costmap_variant=costmap_variant,
        )
        run_episode(spec, on_replan=grab)
    r = np.array(rows, dtype=float)
    return {
        "replans": len(r),
        "costmap_sum_of_dearest_median": round(float(np.median(r[:, 0])), 4),
        "costmap_sum_of_dearest_max": round(float(r[:, 0].max()), 4),
        "share_of_replans_with_a_trajectory_above_0.1": round(float(r[:, 1].mean()), 3),
        "share_of_replans_where_costmap_changed_the_choice": round(float(r[:, 2].mean()), 3),
        "learned_spread_in_region_median": round(float(np.median(r[:, 3])), 2),
    }


def main() -> None:
    result = {
        "grid_softmax (paper's formula; costmap_variant=paper)": measure("paper"),
        "alpha_per_cell (paper's stated intent; paper+alpha_per_cell)": measure(
            "paper+alpha_per_cell"
        ),
        "commit": measured_at(),
        "command": "tools/run.sh python bench/costmap_influence.py",
    }
    out = ROOT / "bench" / "results" / "costmap_influence.json"
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
