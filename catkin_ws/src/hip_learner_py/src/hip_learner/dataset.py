"""Reading collected chunks for training: a shuffling stream over chunk files.

A dataset folder (hip_learner.data) holds `layout*-chunk*.npz` files. Training
streams them in a seeded random order, a few chunks at a time, shuffling the
examples of those chunks together: memory stays at a few chunks however large
the dataset grows.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import torch

from hip_learner.data import chunk_files  # noqa: F401 - where the chunks are, for readers

KEYS = ("rgb", "depth", "past", "future", "action_index")
# What counterfactual labels need besides (hip_learner.negatives): never a model input.
LABEL_KEYS = ("layout", "map_pose")


def load_chunk(path: Path, keys: tuple[str, ...] = KEYS) -> dict[str, np.ndarray]:
    with np.load(path) as data:
        missing = [k for k in keys if k not in data.files]
        if missing:
            raise KeyError(f"{path}: no {', '.join(missing)} (collected by an older collector)")
        return {k: data[k] for k in keys}


def chunk_size(path: Path) -> int:
    """Examples in a chunk, read from the array's header only."""
    with np.load(path) as data:
        return _rows(data, "past")


def _rows(archive, key: str) -> int:
    with archive.zip.open(f"{key}.npy") as f:
        version = np.lib.format.read_magic(f)
        read = (
            np.lib.format.read_array_header_1_0
            if version == (1, 0)
            else np.lib.format.read_array_header_2_0
        )
        shape, _, _ = read(f)
    return shape[0]


def count_examples(folder: str | Path) -> int:
    return sum(chunk_size(f) for f in chunk_files(folder))


def batches(
    folder: str | Path,
    batch_size: int,
    seed: int,
    chunks_at_once: int = 4,
    limit: int | None = None,
    drop_last: bool = True,
    skip: int = 0,
    keys: tuple[str, ...] = KEYS,
) -> Iterator[dict[str, torch.Tensor]]:
    """One pass over the dataset in random order, as dicts of tensors (at most `limit` examples).

    `skip` batches are left out from the start (a resumed epoch); chunk groups
    wholly inside them are not loaded.
    """
    rng = np.random.default_rng(seed)
    files = chunk_files(folder)
    files = [files[i] for i in rng.permutation(len(files))]
    seen = 0
    for start in range(0, len(files), chunks_at_once):
        names = files[start : start + chunks_at_once]
        if not drop_last or limit is not None:
            skip_here = 0
        else:
            sizes = [chunk_size(f) for f in names]
            group_batches = (sum(sizes) - batch_size) // batch_size + 1 if sum(sizes) else 0
            if skip >= group_batches:
                skip -= group_batches
                rng.permutation(sum(sizes))  # keep the random stream as if it had been read
                continue
            skip_here, skip = skip, 0
        group = [load_chunk(f, keys) for f in names]
        merged = {k: np.concatenate([g[k] for g in group]) for k in keys}
        order = rng.permutation(len(merged["past"]))
        stop = len(order) - batch_size + 1 if drop_last else len(order)
        for b in range(0, stop, batch_size):
            if skip_here:
                skip_here -= 1
                continue
            idx = order[b : b + batch_size]
            if limit is not None:
                idx = idx[: limit - seen]
            yield {k: torch.from_numpy(np.ascontiguousarray(merged[k][idx])) for k in keys}
            seen += len(idx)
            if limit is not None and seen >= limit:
                return
