"""How familiar a camera frame is to the learner (ours; beyond the paper).

The imitative model was trained on one world's classes; in front of something it
never saw (a painted wall, a blue box) its log-likelihoods mean little. We measure
that per frame as the Mahalanobis distance of the model's own image feature (its
encoder's pooled convolutional features) from those of its training frames: the
Gaussian of probabilistic PCA (scikit-learn), fitted on a seeded sample of training
frames. The distance is reported in units of the training frames' 95th percentile
(`unfamiliarity`: about 1 or less on familiar scenes, larger on novel ones), so the
planner's adaptive phi needs no knowledge of the feature's scale.

Pure numpy/torch: `fit` is what `python -m hip_learner familiarity` runs; the fitted
statistics live in a small .npz beside the model, with a JSON card.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch

from hip_learner.dataset import chunk_files, load_chunk
from hip_learner.model import ModelConfig, image_tensor, pooled_features


@dataclass(frozen=True)
class FamiliarityConfig:
    model: str  # the TorchScript DIM whose encoder is measured
    data: str  # a collected dataset folder (its training frames)
    out: str  # .npz to write; the card goes beside it (.json)
    frames: int = 6000  # training frames sampled for the fit
    per_chunk: int = 30  # frames taken from each sampled chunk (spread over many layouts)
    seed: int = 0
    batch: int = 128
    layer: str = "pooled"  # image_features' layer
    components: int = 64  # principal directions kept (the rest shares one variance)


class Familiarity:
    """Mahalanobis distance of image features from the training frames' Gaussian, the
    Gaussian of probabilistic PCA: `components` (k, F) with their `variances` (k,) and
    one `noise_variance` for the rest of the feature space, so that a novel direction
    (off the training frames' principal subspace) counts as well as a large step along
    one, and the file stays small (k x F, not F x F)."""

    def __init__(self, mean, components, variances, noise_variance: float, scale: float,
                 layer: str, model_id: str = ""):  # fmt: skip
        self.layer = layer  # image_features' layer the statistics are of
        self.model_id = model_id  # the model they were fitted on (export.model_id)
        self.mean = np.asarray(mean, np.float32)
        self.components = np.asarray(components, np.float32)
        self.variances = np.asarray(variances, np.float32)
        self.noise_variance = float(noise_variance)
        self.scale = float(scale)  # the held-out training frames' 95th percentile distance

    def distance(self, features: np.ndarray) -> np.ndarray:
        """(N, F) features -> (N,) Mahalanobis distances."""
        d = np.atleast_2d(features).astype(np.float32) - self.mean
        z = d @ self.components.T
        residual = d - z @ self.components
        squared = (z * z / self.variances).sum(1) + (residual * residual).sum(1) / max(
            self.noise_variance, 1e-12
        )
        return np.sqrt(squared)

    def unfamiliarity(self, features: np.ndarray) -> np.ndarray:
        """Distance in units of the training frames' 95th percentile."""
        return self.distance(features) / self.scale

    def save(self, path: str | Path, card: dict) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(path, mean=self.mean, components=self.components,
                            variances=self.variances, noise_variance=self.noise_variance,
                            scale=self.scale, layer=self.layer,
                            model_id=self.model_id)  # fmt: skip
        path.with_suffix(".json").write_text(json.dumps(card, indent=2) + "\n")
        return path

    @classmethod
    def load(cls, path: str | Path) -> Familiarity:
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"familiarity statistics {path} do not exist")
        keys = ("mean", "components", "variances", "noise_variance", "scale", "layer", "model_id")
        with np.load(path) as f:
            missing = [k for k in keys if k not in f.files]
            if missing:
                raise ValueError(f"{path}: no {', '.join(missing)}: not written by hip_learner")
            return cls(f["mean"], f["components"], f["variances"], float(f["noise_variance"]),
                       float(f["scale"]), str(f["layer"]), str(f["model_id"]))  # fmt: skip


LAYERS = ("pooled", "projection")


@torch.no_grad()
def image_features(
    module, rgb: np.ndarray, depth: np.ndarray, config: ModelConfig, layer: str = "pooled"
) -> np.ndarray:
    """(N, 100, 100, 3) uint8 and (N, 100, 100) m -> (N, F) features of the model's encoder:
    "pooled", its convolutional features averaged over the image (1280 for MobileNetV2),
    or "projection", what the flow sees (ModelConfig.feature). The projection is trained
    to keep what predicts futures and drops much of what makes a scene new."""
    image = image_tensor(
        torch.from_numpy(np.ascontiguousarray(rgb)), torch.from_numpy(np.ascontiguousarray(depth)),
        config,
    )  # fmt: skip
    encoder = module.encoder
    if layer == "projection":
        return encoder(image).numpy()
    if layer != "pooled":
        raise ValueError(f"feature layer {layer!r}: one of {LAYERS}")
    return pooled_features(encoder, image).numpy()


def sample_frames(folder: str | Path, frames: int, per_chunk: int, seed: int):
    """A seeded sample of (rgb, depth) frames, `per_chunk` from each of enough chunks."""
    rng = np.random.default_rng(seed)
    files = chunk_files(folder)
    order = rng.permutation(len(files))[: max(1, -(-frames // per_chunk))]
    rgb, depth = [], []
    for k in order:
        chunk = load_chunk(files[k], ("rgb", "depth"))
        pick = rng.choice(len(chunk["rgb"]), size=min(per_chunk, len(chunk["rgb"])), replace=False)
        rgb.append(chunk["rgb"][pick])
        depth.append(chunk["depth"][pick])
    return np.concatenate(rgb)[:frames], np.concatenate(depth)[:frames]


def fit(config: FamiliarityConfig, model) -> dict:
    """Fits the statistics on training frames and writes them with their card. `model`
    is config.model loaded (a hip_learner.inference.LoadedModel: its module, config
    and id)."""
    from sklearn.decomposition import PCA

    rgb, depth = sample_frames(config.data, config.frames, config.per_chunk, config.seed)
    features = np.concatenate(
        [
            image_features(
                model.module,
                rgb[k : k + config.batch],
                depth[k : k + config.batch],
                model.config,
                config.layer,
            )  # fmt: skip
            for k in range(0, len(rgb), config.batch)
        ]
    )
    # Half the frames fit the Gaussian, the other half set the scale, so the scale is
    # that of frames the fit has not seen (a fitted frame sits nearer its own mean).
    half = len(features) // 2
    pca = PCA(n_components=config.components, random_state=config.seed).fit(features[:half])
    familiarity = Familiarity(pca.mean_, pca.components_, pca.explained_variance_,
                              pca.noise_variance_, 1.0, config.layer, model.id)  # fmt: skip
    held_out = familiarity.distance(features[half:])
    familiarity.scale = float(np.percentile(held_out, 95))
    card = {
        "what": "Mahalanobis distance of the model's image feature from its training frames "
        "(hip_learner.familiarity); unfamiliarity = distance / scale",
        "model": Path(config.model).name,
        "model_id": model.id,
        "config": asdict(config),
        "feature_size": int(features.shape[1]),
        "frames_fitted": int(half),
        "frames_for_scale": int(len(features) - half),
        "components": config.components,
        "explained_variance_ratio": float(pca.explained_variance_ratio_.sum()),
        "scale": familiarity.scale,
        "held_out_unfamiliarity_percentiles": {
            str(p): float(np.percentile(held_out / familiarity.scale, p)) for p in (50, 95, 99)
        },
        "command": f"python -m hip_learner familiarity --model {config.model} --data "
        f"{config.data} --out {config.out} --frames {config.frames} --seed {config.seed} "
        f"--layer {config.layer}",
    }
    familiarity.save(config.out, card)
    return card
