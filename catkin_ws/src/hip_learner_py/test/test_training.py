"""A few training steps on tiny generated data lower the NLL; the library is k-means."""

import numpy as np
import pytest
import torch

from hip_learner import dataset
from hip_learner.data import chunk_path
from hip_learner.library import fit_library, forward_futures, load_library, save_library
from hip_learner.train import (
    TrainConfig,
    build,
    image_statistics,
    learning_rate,
    loss_of,
    plateaued,
    train,
    validate,
)


@pytest.mark.parametrize("kind", ["dim", "bc"])
def test_a_few_steps_lower_the_validation_loss(tmp_path, kind, write_chunks):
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


def test_validation_prices_the_image_by_giving_each_example_another_ones(tmp_path, write_chunks):
    write_chunks(tmp_path / "train", 64, seed=0)
    write_chunks(tmp_path / "val", 100, seed=1)  # brightness differs between examples
    config = TrainConfig(
        train=str(tmp_path / "train"),
        val=str(tmp_path / "val"),
        out=str(tmp_path / "run"),
        modality="rgb",
        encoder_width=0.35,
        threads=1,
        val_examples=100,
        max_steps=0,
    )
    model = build(config)
    model.encoder.set_statistics(*image_statistics(config.train, config))
    model.train()
    with torch.no_grad():  # batch-norm statistics of real images (at init they null the image)
        for b in dataset.batches(config.train, 32, seed=0):
            loss_of(model, b, config, perturb=False)
    model.eval()
    batch = next(dataset.batches(config.val, 100, seed=0, drop_last=False))
    neighbours = {**batch, "rgb": batch["rgb"].roll(1, 0), "depth": batch["depth"].roll(1, 0)}
    with torch.no_grad():
        shuffled = loss_of(model, batch, config, perturb=False, shuffle_images=True)
        assert shuffled.item() == loss_of(model, neighbours, config, perturb=False).item()
    same = tmp_path / "same"  # every image alike: another example's image is the same image
    write_chunks(same, 100, seed=1)
    with np.load(chunk_path(same, 0, 0)) as f:
        arrays = dict(f)
    arrays["rgb"][:] = 128
    np.savez_compressed(chunk_path(same, 0, 0), **arrays)
    real, shuffled = validate(model, TrainConfig(**{**config.__dict__, "val": str(same)}), None)
    assert shuffled == pytest.approx(real, abs=1e-5)


def test_image_statistics_are_the_models_own_buffers_saved_with_it(tmp_path, write_chunks):
    write_chunks(tmp_path / "train", 64, seed=0)
    write_chunks(tmp_path / "val", 32, seed=1)
    config = TrainConfig(
        train=str(tmp_path / "train"),
        val=str(tmp_path / "val"),
        out=str(tmp_path / "run"),
        modality="rgb",
        encoder_width=0.35,
        batch_size=16,
        epochs=1,
        threads=1,
        val_examples=32,
    )
    train(config)
    weights = torch.load(tmp_path / "run" / "best.pt")  # one whole epoch: a best epoch
    mean, std = image_statistics(config.train, config)
    torch.testing.assert_close(weights["encoder.mean"].flatten(), torch.tensor(mean))
    assert 0.2 < mean[0] < 0.8 and std[0] > 0.05  # brightness 255 * U(0.2, 1)


def test_resuming_inside_an_epoch_gives_the_batches_it_would_have_given(tmp_path, write_chunks):
    for k in range(5):
        write_chunks(tmp_path, 100, seed=k, chunk=k)
    whole = [b["future"] for b in dataset.batches(tmp_path, 16, seed=7, chunks_at_once=2)]
    resumed = [
        b["future"] for b in dataset.batches(tmp_path, 16, seed=7, chunks_at_once=2, skip=15)
    ]
    assert len(resumed) == len(whole) - 15
    for a, b in zip(whole[15:], resumed, strict=True):
        torch.testing.assert_close(a, b)
    assert dataset.count_examples(tmp_path) == 500


def test_the_learning_rate_decays_along_a_cosine_to_its_final_fraction():
    config = TrainConfig(train="", val="", out="", lr=1e-3, lr_final=0.02)
    assert learning_rate(config, 0, 100) == pytest.approx(1e-3)
    assert learning_rate(config, 50, 100) == pytest.approx(0.5 * (1e-3 + 2e-5))
    assert learning_rate(config, 100, 100) == pytest.approx(2e-5)
    assert learning_rate(config, 150, 100) == pytest.approx(2e-5)


def test_training_stops_when_validation_has_plateaued():
    config = TrainConfig(train="", val="", out="", patience=2, min_improvement=0.05)
    assert not plateaued([-10.0, -11.0], config)  # too few epochs to tell
    assert not plateaued([-10.0, -11.0, -11.2], config)  # still improving
    assert plateaued([-10.0, -11.0, -11.02, -10.99], config)  # < 0.05 nats in 2 epochs
    assert not plateaued([-10.0, -11.0, -11.02, -11.1], config)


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


@pytest.mark.parametrize("modality, channels", [("rgb", slice(0, 3)), ("depth", slice(3, 4))])
def test_rgbd_weights_start_a_model_of_fewer_channels(tmp_path, modality, channels):
    from hip_learner.train import load_initial_weights

    source = build(TrainConfig(train="", val="", out="", encoder_width=0.35))
    source.encoder.set_statistics([0.1, 0.2, 0.3, 0.4], [1.0, 2.0, 3.0, 4.0])
    torch.save(source.state_dict(), tmp_path / "best.pt")
    target = build(TrainConfig(train="", val="", out="", modality=modality, encoder_width=0.35))
    load_initial_weights(target, str(tmp_path / "best.pt"), modality)
    first = "encoder.features.0.0.weight"
    assert torch.equal(target.state_dict()[first], source.state_dict()[first][:, channels])
    assert torch.equal(target.encoder.std, source.encoder.std[:, channels])
    assert torch.equal(target.past_net[0].weight, source.past_net[0].weight)  # the rest as is


def test_an_exported_model_starts_training_with_its_weights(tmp_path):
    from hip_learner.export import save_model
    from hip_learner.train import load_initial_weights

    source = build(TrainConfig(train="", val="", out="", encoder_width=0.35))
    source.encoder.set_statistics([0.1, 0.2, 0.3, 0.4], [1.0, 2.0, 3.0, 4.0])
    save_model(source, tmp_path / "exported.pt", {"kind": "dim", "modality": "rgbd"})
    target = build(TrainConfig(train="", val="", out="", encoder_width=0.35))
    load_initial_weights(target, str(tmp_path / "exported.pt"), "rgbd")
    for key, value in source.state_dict().items():
        assert torch.equal(target.state_dict()[key], value), key


def test_weights_of_another_module_are_refused_by_name(tmp_path):
    from hip_learner.train import load_initial_weights

    torch.jit.script(torch.nn.Linear(2, 2)).save(str(tmp_path / "exported.pt"))
    model = build(TrainConfig(train="", val="", out="", encoder_width=0.35))
    with pytest.raises(ValueError, match="exported.pt: its weights do not fit"):
        load_initial_weights(model, str(tmp_path / "exported.pt"), "rgbd")
