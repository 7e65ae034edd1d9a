"""A few training steps on tiny generated data lower the NLL; the library is k-means."""

from pathlib import Path

import numpy as np
import pytest
import torch

from hip_learner.library import fit_library, forward_futures, load_library, save_library
from hip_learner.train import TrainConfig, train


def write_chunks(folder: Path, n: int, seed: int) -> None:
    """Synthetic examples: straight futures whose speed shows in the image's brightness."""
    rng = np.random.default_rng(seed)
    folder.mkdir(parents=True)
    speed = rng.uniform(0.2, 1.0, n).astype(np.float32)
    steps = 0.2 * np.arange(1, 11, dtype=np.float32)
    future = np.stack([speed[:, None] * steps, np.zeros((n, 10), np.float32)], axis=-1)
    past = -future[:, ::-1]
    rgb = np.repeat((255 * speed)[:, None, None, None], 3, axis=-1) * np.ones((n, 100, 100, 3))
    np.savez_compressed(
        folder / "layout0000-chunk0000.npz",
        rgb=rgb.astype(np.uint8),
        depth=np.full((n, 100, 100), 10.0, np.float16),
        past=past,
        future=future,
        action_index=np.zeros(n, np.int16),
    )


@pytest.mark.parametrize("kind", ["dim", "bc"])
def test_a_few_steps_lower_the_validation_loss(tmp_path, kind):
    write_chunks(tmp_path / "train", 256, seed=0)
    write_chunks(tmp_path / "val", 64, seed=1)
    config = TrainConfig(
        train=str(tmp_path / "train"),
        val=str(tmp_path / "val"),
        out=str(tmp_path / "run"),
        kind=kind,
        modality="rgb",
        batch_size=16,
        epochs=1,
        log_every=1000,
        threads=1,
        val_examples=64,
        max_steps=0,
    )
    torch.manual_seed(0)
    before = train(config)["val_loss"]
    config = TrainConfig(**{**config.__dict__, "max_steps": 12})
    after = train(config)  # resumes the run folder from step 0
    assert after["steps"] == 12
    assert after["val_loss"] < before
    assert (tmp_path / "run" / "checkpoint.pt").exists()


def test_library_is_kmeans_of_futures_and_round_trips(tmp_path):
    rng = np.random.default_rng(0)
    ends = np.array([[2.0, 0.0], [1.5, 1.0], [1.5, -1.0]])
    futures = np.concatenate(
        [np.linspace(0, 1, 10)[None, :, None] * e + rng.normal(0, 0.01, (50, 10, 2)) for e in ends]
    )
    library = fit_library(futures, k=3)
    assert library.shape == (3, 10, 2)
    found = sorted(map(tuple, np.round(library[:, -1], 1)))
    assert found == sorted(map(tuple, ends))
    path = save_library(tmp_path / "lib.csv", library, ["test"])
    np.testing.assert_allclose(load_library(path), library, atol=1e-4)
    assert path.read_text().startswith("# hip-trajectory-library-v1\n# K=3 H=10")
    with pytest.raises(ValueError, match="fewer than K"):
        fit_library(futures[:2], k=3)


def test_library_leaves_out_futures_that_end_behind():
    futures = np.zeros((3, 10, 2), np.float32)
    futures[0, -1] = (2.0, 0.0)
    futures[1, -1] = (-1.0, 0.5)  # a U-turn or a bounce
    futures[2, -1] = (0.5, 1.5)
    kept = forward_futures(futures)
    assert len(kept) == 2 and (kept[:, -1, 0] > 0).all()
