"""ROS-free core of the trajectory scoring service: request checks and clamping.

The service answers one log-likelihood per trajectory; every way a request or
the model can be unusable has its own message, so the caller can log why it
drove on the costmap alone.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np


class ScoringError(ValueError):
    """A request that cannot be scored; the message says why."""


def trajectories_from_request(
    positions: Sequence[float],
    num_trajectories: int,
    horizon: int,
    model_horizon: int | None = None,
) -> np.ndarray:
    """Checks a flat K*H*2 request and returns it as a (K, H, 2) float32 array."""
    if num_trajectories <= 0:
        raise ScoringError(f"num_trajectories must be positive, got {num_trajectories}")
    if horizon <= 0:
        raise ScoringError(f"horizon must be positive, got {horizon}")
    if model_horizon is not None and horizon != model_horizon:
        raise ScoringError(f"horizon is {horizon} but the model predicts {model_horizon} positions")
    expected = num_trajectories * horizon * 2
    if len(positions) != expected:
        raise ScoringError(
            f"positions has {len(positions)} values, expected K*H*2 = {expected} "
            f"(K={num_trajectories}, H={horizon})"
        )
    trajectories = np.asarray(positions, dtype=np.float32).reshape(num_trajectories, horizon, 2)
    finite = np.isfinite(trajectories).all(axis=(1, 2))
    if not finite.all():
        bad = np.flatnonzero(~finite)
        raise ScoringError(
            f"positions contain NaN or inf in {bad.size} trajectories (first: index {bad[0]})"
        )
    return trajectories


def clamp_log_likelihoods(log_likelihoods: np.ndarray, eta: float) -> np.ndarray:
    """Clamps log q from above at eta, the sigma-induced bound (paper Table I).

    A NaN from the model is an error, not a score.
    """
    values = np.asarray(log_likelihoods, dtype=np.float32)
    if np.isnan(values).any():
        raise ScoringError("the model produced NaN log-likelihoods")
    return np.minimum(values, np.float32(eta))


def check_model_file(path: str | Path) -> Path:
    """Returns the model path if it is a readable file, else raises naming the problem."""
    path = Path(path)
    if not path.exists():
        raise ScoringError(f"model file {path} does not exist")
    if not path.is_file():
        raise ScoringError(f"model path {path} is not a file")
    return path
