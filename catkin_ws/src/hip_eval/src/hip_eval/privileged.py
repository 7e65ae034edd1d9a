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
