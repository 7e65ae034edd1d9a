"""The trajectory library: K-means centroids of the training futures (paper, "Fast planning").

File format (models/trajectory_library.csv), read by hip_planner's C++ core:

    # hip-trajectory-library-v1
    # K=200 H=10 dt=0.2 frame=base_link units=m
    # <free-form provenance lines>
    x1,y1,x2,y2,...,x10,y10          <- one line per trajectory, K lines

Each line is one trajectory: the H future positions 0.2 s apart, in the robot
frame at the start (x forward, y left, metres); the start (0, 0) is implicit.
Lines starting with '#' are comments.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

HEADER = "hip-trajectory-library-v1"


def forward_futures(futures: np.ndarray, min_end_x: float = 0.1) -> np.ndarray:
    """The futures that end ahead of the robot: the ones a forward-driving tracker can follow.

    Random driving also records rare U-turns and bounces off obstacles that end behind
    the start; a library trajectory like that would win whenever the goal is behind and
    then make the robot spin in place under the PID (seen in the demo), so they are left
    out of the library (not of the learner's data).
    """
    return futures[futures[:, -1, 0] >= min_end_x]


def fit_library(futures: np.ndarray, k: int = 200, seed: int = 0) -> np.ndarray:
    """K-means over (N, H, 2) futures -> (K, H, 2) centroids, ordered by their end's angle."""
    from sklearn.cluster import KMeans

    n, h, _ = futures.shape
    if n < k:
        raise ValueError(f"{n} futures are fewer than K = {k}")
    km = KMeans(n_clusters=k, n_init=4, random_state=seed).fit(futures.reshape(n, 2 * h))
    centroids = km.cluster_centers_.reshape(k, h, 2).astype(np.float32)
    order = np.lexsort(
        (
            np.linalg.norm(centroids[:, -1], axis=1),
            np.arctan2(centroids[:, -1, 1], centroids[:, -1, 0]),
        )
    )
    return centroids[order]


def save_library(path: str | Path, library: np.ndarray, provenance: list[str]) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    k, h, _ = library.shape
    lines = [f"# {HEADER}", f"# K={k} H={h} dt=0.2 frame=base_link units=m"]
    lines += [f"# {p}" for p in provenance]
    lines += [",".join(f"{v:.4f}" for v in row) for row in library.reshape(k, 2 * h)]
    path.write_text("\n".join(lines) + "\n")
    return path


def load_library(path: str | Path) -> np.ndarray:
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"trajectory library {path} does not exist")
    text = path.read_text().splitlines()
    if not text or text[0] != f"# {HEADER}":
        raise ValueError(f"{path}: first line must be '# {HEADER}'")
    rows = [list(map(float, line.split(","))) for line in text if line and not line.startswith("#")]
    data = np.array(rows, dtype=np.float32)
    if data.ndim != 2 or data.shape[1] % 2:
        raise ValueError(f"{path}: every line needs 2H numbers")
    return data.reshape(len(data), -1, 2)
