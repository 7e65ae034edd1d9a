"""A diagnostic, never a method: the learned term of a learner that knew every obstacle.

`learner,privileged=1` and `hip,privileged=1` score the library with the model's
log q minus PENALTY for each trajectory that passes within RADIUS of a rigid part
(the simulator's ground truth, husky_sim.clearance): what the Learner and HIP would
do if the model had learned obstacles perfectly, an upper bound for the learned term.
"""

from __future__ import annotations

import numpy as np

from hip_learner.frames import to_world_frame
from husky_sim.clearance import ClearanceMap, colliding

PENALTY = 1000.0  # nats off log q: below every trajectory that collides with nothing


def privileged_scores(scores: np.ndarray, clearance: ClearanceMap, positions: np.ndarray,
                      pose: tuple) -> np.ndarray:  # fmt: skip
    """log q with PENALTY taken off each colliding trajectory of the (K, H, 2) robot-frame
    library placed at the map-frame pose (x, y, yaw)."""
    hit = colliding(clearance, to_world_frame(positions, pose))
    return np.asarray(scores, dtype=np.float64) - PENALTY * hit


# `hip,privileged_grid=1` and `costmap,privileged_grid=1`: the cost grid of a LiDAR that
# told grass from rigid parts (what no height band does: docs/SIMULATOR.md), an upper
# bound for a cell-level grass classifier. Lethal cells farther than LETHAL_MARGIN from
# every rigid part and every cell of ground steeper than the costmap's max_slope (the
# clearance map of `grid_clearance`) are cleared for the cost-to-go and the admissibility
# rule, and the costmap term costs nothing farther than COST_MARGIN from them (its
# inflation beyond is lost; the footprint's corners lie 0.74 m from its centre).
LETHAL_MARGIN = 0.25  # m: a rigid part's own cells (0.1 m) and their band's
COST_MARGIN = 0.5  # m


def grass_free_costs(costs: np.ndarray, xy: np.ndarray, clearance: ClearanceMap,
                     map_from_odom: tuple) -> np.ndarray:  # fmt: skip
    """The costmap term's (N,) costs at the (N, 2) odom-frame points, 0 where no rigid
    part lies within COST_MARGIN."""
    out = np.array(costs, dtype=np.float32)
    out[clearance.clearance(to_world_frame(xy, map_from_odom)) > COST_MARGIN] = 0.0
    return out


def grass_free_raw(raw: np.ndarray, origin, resolution: float, clearance: ClearanceMap,
                   map_from_odom: tuple) -> np.ndarray:  # fmt: skip
    """The grid's (H, W) C' (odom frame, row = y) with every known cell farther than
    LETHAL_MARGIN from a rigid part set free (0); unknown (255) cells stay unknown."""
    out = np.array(raw, dtype=np.uint8)
    rows, cols = np.nonzero((out > 0) & (out != 255))
    centres = np.asarray(origin, dtype=float)[:2] + resolution * (np.stack([cols, rows], -1) + 0.5)
    far = clearance.clearance(to_world_frame(centres, map_from_odom)) > LETHAL_MARGIN
    out[rows[far], cols[far]] = 0
    return out
