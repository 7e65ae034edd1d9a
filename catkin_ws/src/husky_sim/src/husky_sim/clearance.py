"""Ground-truth clearance: how far any point of a world is from its nearest rigid part.

What the simulator knows and no robot does: the learner's privileged diagnostic
(hip_eval.privileged), its quality gates (bench/bench_learner_quality.py) and the
counterfactual labels of training (hip_learner.negatives) all ask it whether a
library trajectory placed at a pose would pass too close to a rigid part.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

RADIUS = 0.45  # m from a trajectory's positions to a rigid part's footprint: colliding
RESOLUTION = 0.05  # m, of the ground-truth clearance grid


class ClearanceMap:
    """Distance from any point to the nearest rigid part (ground truth, to within about a
    cell's half-diagonal, 3.5 cm): the distance to the centre of the nearest blocked cell
    of the simulator's obstacle map, found by a distance transform."""

    def __init__(self, sim, resolution: float = RESOLUTION, max_slope_deg: float = 0.0):
        # With max_slope_deg: from the strong oracle's map, where ground steeper than that
        # and cells outside the geofence block too (the privileged grid keeps them).
        grid, origin, res = (sim.global_map(resolution, max_slope_deg) if max_slope_deg > 0
                             else sim.obstacle_map(resolution))  # fmt: skip
        # A cell is blocked when a footprint comes within its half-diagonal of its centre,
        # and every footprint point lies in a blocked cell: so the distance to the nearest
        # blocked centre is the clearance to within that half-diagonal either way.
        self.origin = np.asarray(origin, dtype=float)
        self.resolution = float(res)
        self.blocked = bool(grid.any())
        _, (rows, cols) = ndimage.distance_transform_edt(grid == 0, return_indices=True)
        self.nearest = np.stack([cols, rows], -1).astype(np.int32)  # (H, W, 2): x, y index

    def clearance(self, xy: np.ndarray) -> np.ndarray:
        """(..., 2) map-frame points -> (...) metres to the nearest rigid part (0 inside
        one; points off the map, or a world without rigid parts, count as free)."""
        xy = np.asarray(xy, dtype=float)
        ij = np.floor((xy - self.origin) / self.resolution).astype(int)
        h, w = self.nearest.shape[:2]
        inside = (ij[..., 0] >= 0) & (ij[..., 0] < w) & (ij[..., 1] >= 0) & (ij[..., 1] < h)
        d = np.full(ij.shape[:-1], np.inf)
        if self.blocked:
            cell = self.nearest[ij[..., 1][inside], ij[..., 0][inside]]
            centre = self.origin + self.resolution * (cell + 0.5)
            d[inside] = np.linalg.norm(xy[inside] - centre, axis=-1)
        return np.maximum(d, 0.0)


def colliding(clearance: ClearanceMap, world: np.ndarray) -> np.ndarray:
    """(K,) whether each of (K, H, 2) map-frame trajectories (a library placed at a pose:
    hip_learner.frames.to_world_frame) passes within RADIUS of a rigid part."""
    return (clearance.clearance(world) < RADIUS).any(axis=1)
