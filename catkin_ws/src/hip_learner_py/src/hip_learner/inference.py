"""A shipped model at work, without ROS: the observation in, scores or a control out.

`LoadedModel` is what the learner's services (`ros_services`) and the in-process
evaluation (`hip_planner.episode`) both run, so a model scores the same under
either. Errors are :class:`~hip_learner.scoring.ScoringError` naming the problem.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from hip_learner.export import ETA, load_model, model_id
from hip_learner.familiarity import Familiarity, image_features
from hip_learner.model import ModelConfig, image_tensor
from hip_learner.scoring import (
    ScoringError,
    clamp_log_likelihoods,
    control_from_logits,
    goal_within,
)


def familiarity_path(model_path: str | Path) -> Path:
    """Where a model's familiarity statistics live: `<model>_familiarity.npz` beside it."""
    p = Path(model_path)
    return p.with_name(f"{p.stem}_familiarity.npz")


class LoadedModel:
    """A TorchScript model of `kind` ("dim" or "bc") with its metadata and input config,
    and its familiarity statistics when they lie beside it (`familiarity_path`) and were
    fitted on this very file (else `familiarity` is None and `familiarity_note` says why).

    Raises hip_learner.export.ModelLoadError when the file is missing or unusable.
    """

    def __init__(self, path: str, kind: str):
        self.module, self.meta = load_model(path, kind=kind)
        self.kind = kind
        self.config = ModelConfig(
            modality=self.meta["modality"],
            horizon=self.meta["H"],
            past=self.meta["H_past"],
            depth_max=self.meta.get("depth_max", 30.0),
        )
        self.id = model_id(path, self.meta)
        self.familiarity, self.familiarity_note = None, "no familiarity statistics"
        stats = familiarity_path(path)
        if kind == "dim" and stats.is_file():
            try:
                f = Familiarity.load(stats)
            except ValueError as error:
                self.familiarity_note = str(error)
            else:
                if f.model_id == self.id:
                    self.familiarity, self.familiarity_note = f, f"familiarity: {stats.name}"
                else:
                    self.familiarity_note = (
                        f"{stats.name} was fitted on {f.model_id}, not on {self.id}: not used"
                    )

    def warm_up(self, calls: int = 3, trajectories: int = 200) -> None:
        """A few calls on a blank observation: TorchScript optimises a module during its
        first calls (hundreds of ms each), which a service would otherwise spend on its
        first requests, past the planner's timeout."""
        rgb = np.zeros((100, 100, 3), np.uint8)
        depth = np.full((100, 100), 10.0, np.float32)
        past = np.zeros((self.config.past, 2), np.float32)
        for _ in range(calls):
            if self.kind == "dim":
                futures = np.zeros((trajectories, self.config.horizon, 2), np.float32)
                self.score(rgb, depth, past, futures)
            else:
                self.control(rgb, depth, past, (2.0, 0.0), 2.0)

    def image(self, rgb: np.ndarray, depth: np.ndarray) -> torch.Tensor:
        """(100, 100, 3) uint8 and (100, 100) metres -> the model's (1, C, 100, 100) input."""
        return image_tensor(  # a copy: a message's buffer is read-only, and torch warns of it
            torch.from_numpy(np.array(rgb, dtype=np.uint8))[None],
            torch.from_numpy(np.array(depth, dtype=np.float32))[None],
            self.config,
        )

    @torch.no_grad()
    def score(
        self,
        rgb: np.ndarray,
        depth: np.ndarray,
        past: np.ndarray,
        trajectories: np.ndarray,
        eta: float = ETA,
    ) -> np.ndarray:
        """log q of (K, H, 2) trajectories (robot frame) given the frame and (H_past, 2) past
        positions, clamped at eta; the image is encoded once."""
        if trajectories.ndim != 3 or trajectories.shape[1:] != (self.config.horizon, 2):
            raise ScoringError(
                f"trajectories of shape {trajectories.shape}, the model scores "
                f"(K, {self.config.horizon}, 2)"
            )
        scores = self.module.score(
            self.image(rgb, depth),
            torch.from_numpy(np.asarray(past, dtype=np.float32))[None],
            torch.from_numpy(np.asarray(trajectories, dtype=np.float32)),
        )
        return clamp_log_likelihoods(scores.numpy(), eta)

    @torch.no_grad()
    def unfamiliarity(self, rgb: np.ndarray, depth: np.ndarray) -> float:
        """How unfamiliar the frame is to the model (hip_learner.familiarity); NaN without
        statistics."""
        if self.familiarity is None:
            return float("nan")
        features = image_features(self.module, np.asarray(rgb)[None], np.asarray(depth)[None],
                                  self.config, self.familiarity.layer)  # fmt: skip
        return float(self.familiarity.unfamiliarity(features)[0])

    @torch.no_grad()
    def control(
        self, rgb: np.ndarray, depth: np.ndarray, past: np.ndarray, goal, goal_distance: float
    ) -> tuple[int, float, tuple[float, float]]:
        """BC: (action index, probability, (v, w)) for a goal (x, y) in the robot frame."""
        g = goal_within(goal, goal_distance)
        logits = self.module(
            self.image(rgb, depth),
            torch.from_numpy(np.asarray(past, dtype=np.float32))[None],
            torch.from_numpy(g)[None],
        )
        return control_from_logits(logits[0].numpy(), self.meta.get("actions"))
