"""Counterfactual negatives: the labels come from the world, and the term teaches the
model what maximum likelihood on image-blind futures cannot."""

import json
from pathlib import Path

import numpy as np
import torch

from hip_learner.data import chunk_path
from hip_learner.library import save_library
from hip_learner.model import image_tensor
from hip_learner.negatives import CounterfactualLabels, pick, ranking_loss
from hip_learner.train import TrainConfig, build, train

BRINGUP = Path(__file__).resolve().parents[2] / "hip_bringup"
TINY = str(BRINGUP / "worlds" / "tiny.yaml")
STEPS = 0.2 * np.arange(1, 11)
AHEAD = np.stack([STEPS, np.zeros(10)], -1)  # 2 m straight ahead
BESIDE = STEPS[:, None] * [np.cos(0.55), np.sin(0.55)]  # 2 m, 0.55 rad to the left
RIGHT = BESIDE * [1.0, -1.0]  # and to the right: both pass 0.55 m from the bush
FACING = (2.0, 0.0, 0.0)  # tiny.yaml's bush (radius 0.5) is at (4, 0): AHEAD hits it
AWAY = (2.0, 0.0, np.pi)


def test_labels_place_the_library_at_the_examples_true_pose():
    labels = CounterfactualLabels(TINY, np.stack([AHEAD, BESIDE]))
    hit = labels(np.array([0, 0]), np.array([FACING, AWAY]))
    assert hit.tolist() == [[True, False], [False, False]]


def test_pick_draws_each_group_from_its_own_pool():
    hit = np.array([[True, False, False, True], [False, False, False, False]])
    colliding, free, has_colliding, has_free = pick(hit, 3, np.random.default_rng(0))
    assert set(colliding[0]) <= {0, 3} and set(free[0]) <= {1, 2} and set(free[1]) <= {0, 1, 2, 3}
    assert has_colliding.tolist() == [True, False] and has_free.tolist() == [True, True]


def test_hardest_picks_are_the_colliding_trajectories_the_model_likes_most():
    hit = np.array([[True, True, False, True, True], [True, False, False, False, False]])
    log_q = np.array([[-5.0, 3.0, 9.0, 1.0, -2.0], [0.0, 0.0, 0.0, 0.0, 0.0]])
    colliding, _, _, _ = pick(hit, 3, np.random.default_rng(0), log_q, hardest=2)
    # The free trajectory 2 is the most likely but not a negative; 1 then 3 are.
    assert colliding[0, :2].tolist() == [1, 3] and set(colliding[0]) <= {0, 1, 3, 4}
    # One colliding trajectory only: no ranking to do, the random draw stands.
    assert colliding[1].tolist() == [0, 0, 0]


def test_the_ranking_loss_counts_only_the_pairs_it_is_given():
    colliding = torch.tensor([[0.0], [100.0]])
    reference = torch.tensor([[20.0, 100.0], [0.0, 0.0]])
    mask = torch.tensor([[True, False], [True, True]])
    # Example 0: one pair, 20 nats below its reference with a 10 nat margin: ~softplus(-10).
    # Example 1 has no colliding trajectory: left out.
    loss = ranking_loss(colliding, reference, mask, torch.tensor([True, False]), 10.0)
    assert abs(loss.item() - np.log1p(np.exp(-10.0))) < 1e-6


PAST = {True: -AHEAD[::-1], False: -0.5 * AHEAD[::-1]}  # facing: came at 1 m/s, else 0.5


def write_scene_chunk(folder: Path, n: int, seed: int) -> None:
    """Collision-free examples in tiny.yaml: at AWAY the futures go AHEAD, BESIDE or RIGHT;
    at FACING only BESIDE or RIGHT, as collection keeps them: none drives AHEAD into the
    bush. What tells the two apart is the past (the image would too on real data, but an
    encoder takes far more steps to learn than a unit test has)."""
    rng = np.random.default_rng(seed)
    folder.mkdir(parents=True, exist_ok=True)
    facing = rng.uniform(size=n) < 0.5
    choice = rng.integers(0, np.where(facing, 2, 3))
    future = np.stack([BESIDE, RIGHT, AHEAD])[choice]
    past = np.where(facing[:, None, None], PAST[True], PAST[False])
    np.savez_compressed(
        chunk_path(folder, 0, 0),
        rgb=rng.integers(0, 256, (n, 100, 100, 3), dtype=np.uint8),
        depth=np.full((n, 100, 100), 10.0, np.float16),
        past=past.astype(np.float32),
        future=(future + rng.normal(0, 0.02, future.shape)).astype(np.float32),
        action_index=np.zeros(n, np.int16),
        layout=np.zeros(n, np.int32),
        map_pose=np.where(facing[:, None], FACING, AWAY),
    )
    (folder / "dataset.json").write_text(json.dumps({"config": {"world": TINY}}))


def gap(run: Path, config: TrainConfig) -> float:
    """log q(AHEAD) - log q(BESIDE) facing the bush, minus the same facing away."""
    model = build(config)
    model.load_state_dict(torch.load(run / "checkpoint.pt", weights_only=False)["model"])
    model.eval()
    rgb = torch.from_numpy(np.random.default_rng(2).integers(0, 256, (1, 100, 100, 3), np.uint8))
    image = image_tensor(rgb, torch.full((1, 100, 100), 10.0), config.model_config())
    library = torch.from_numpy(np.stack([AHEAD, BESIDE])).float()
    ahead_over_beside = []
    with torch.no_grad():
        for facing in (True, False):
            past = torch.from_numpy(PAST[facing].copy()).float()[None]
            log_q = model.score(image, past, library)
            ahead_over_beside.append((log_q[0] - log_q[1]).item())
    return ahead_over_beside[0] - ahead_over_beside[1]


def test_the_term_moves_mass_off_what_the_image_shows_blocked(tmp_path):
    write_scene_chunk(tmp_path / "train", 256, seed=0)
    write_scene_chunk(tmp_path / "val", 32, seed=1)
    library = tmp_path / "library.csv"
    save_library(library, np.stack([AHEAD, BESIDE, RIGHT]), ["test"])
    gaps = {}
    for name, negatives in (("nll", None), ("negatives", str(library))):
        config = TrainConfig(
            train=str(tmp_path / "train"),
            val=str(tmp_path / "val"),
            out=str(tmp_path / name),
            modality="rgb",
            batch_size=16,
            # 6 epochs left the term's gap only 0.3 nats below NLL's on an AVX-512 machine
            # (the float path differs by CPU); after 10 it is 6.5 nats below there.
            epochs=10,
            log_every=1000,
            threads=1,
            val_examples=32,
            encoder_width=0.35,
            encoder_input=32,
            negatives=negatives,
            negatives_per_group=1,
        )
        torch.manual_seed(0)
        train(config)
        gaps[name] = gap(tmp_path / name, config)
    # Maximum likelihood learns it slowly (AHEAD is only missing from the facing
    # examples); the term ranks it below the free ones where the bush is in the way.
    assert gaps["negatives"] < gaps["nll"] - 1.0, gaps
