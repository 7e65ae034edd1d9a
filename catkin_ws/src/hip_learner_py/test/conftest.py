"""Fixtures shared by hip_learner's tests."""

from pathlib import Path

import numpy as np
import pytest

from hip_learner.data import chunk_path


def _write_chunks(folder: Path, n: int, seed: int, chunk: int = 0) -> None:
    """Synthetic examples: straight futures whose speed shows in the image's brightness."""
    rng = np.random.default_rng(seed)
    folder.mkdir(parents=True, exist_ok=True)
    speed = rng.uniform(0.2, 1.0, n).astype(np.float32)
    steps = 0.2 * np.arange(1, 11, dtype=np.float32)
    future = np.stack([speed[:, None] * steps, np.zeros((n, 10), np.float32)], axis=-1)
    past = -future[:, ::-1]
    rgb = np.repeat((255 * speed)[:, None, None, None], 3, axis=-1) * np.ones((n, 100, 100, 3))
    np.savez_compressed(
        chunk_path(folder, 0, chunk),
        rgb=rgb.astype(np.uint8),
        depth=np.full((n, 100, 100), 10.0, np.float16),
        past=past,
        future=future,
        action_index=np.zeros(n, np.int16),
    )


@pytest.fixture
def write_chunks():
    """write_chunks(folder, n, seed, chunk=0): a chunk of n synthetic examples."""
    return _write_chunks
