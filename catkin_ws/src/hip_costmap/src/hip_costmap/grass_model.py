"""The costmap's grass classifier: trained here (scikit-learn), read by the C++ costmap
(hip_costmap.GrassClassifier, grass_classifier.hpp) from the text file `write` makes.

A model is gradient-boosted trees over the features of an obstacle cell (CELL_FEATURES)
that say P(rigid); a cell below its threshold is passable (tall grass) and leaves the
obstacle layer. Pure numpy and scikit-learn: the labels come from elsewhere
(hip_eval.grass_labels, the robot's own drives).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hip_costmap import CELL_FEATURES


@dataclass(frozen=True)
class GrassModelConfig:
    max_iter: int = 200  # trees
    learning_rate: float = 0.1
    max_leaf_nodes: int = 31
    rigid_kept: float = 0.99  # the threshold keeps this share of rigid training cells lethal
    seed: int = 0


def fit(x: np.ndarray, y: np.ndarray, config: GrassModelConfig | None = None):
    """Trees over (M, F) float32 features and (M,) labels (1 rigid, 0 passable)."""
    config = config or GrassModelConfig()
    from sklearn.ensemble import HistGradientBoostingClassifier

    if x.ndim != 2 or x.shape[1] != len(CELL_FEATURES):
        raise ValueError(f"features must be M x {len(CELL_FEATURES)}, got {x.shape}")
    if set(np.unique(y)) != {0, 1}:
        raise ValueError("labels must hold both classes, 0 (passable) and 1 (rigid)")
    model = HistGradientBoostingClassifier(
        max_iter=config.max_iter, learning_rate=config.learning_rate,
        max_leaf_nodes=config.max_leaf_nodes, random_state=config.seed,
        early_stopping=False,
    )  # fmt: skip
    # float32 in, as the C++ reads them: its comparisons are then the same.
    return model.fit(np.asarray(x, np.float32).astype(np.float64), y)


def threshold_keeping(p_rigid: np.ndarray, y: np.ndarray, rigid_kept: float) -> float:
    """The P(rigid) below which cells are passable that keeps `rigid_kept` of the rigid
    cells (y == 1) at or above it."""
    return float(np.quantile(p_rigid[y == 1], 1.0 - rigid_kept))


def write(model, path: str | Path, threshold: float, range_m: float) -> None:
    """The model in grass_classifier.hpp's text format."""
    baseline = float(np.asarray(model._baseline_prediction).ravel()[0])
    lines = ["hip_grass_classifier 1", "features " + " ".join(CELL_FEATURES),
             f"range {range_m!r}", f"threshold {threshold!r}", f"baseline {baseline!r}",
             f"trees {len(model._predictors)}"]  # fmt: skip
    for (predictor,) in model._predictors:  # binary: one tree an iteration
        nodes = predictor.nodes
        lines.append(f"nodes {len(nodes)}")
        for node in nodes:
            leaf = bool(node["is_leaf"])
            lines.append(
                f"{-1 if leaf else int(node['feature_idx'])} {float(node['num_threshold'])!r} "
                f"{int(node['left'])} {int(node['right'])} {float(node['value'])!r}"
            )
    Path(path).write_text("\n".join(lines) + "\n")
