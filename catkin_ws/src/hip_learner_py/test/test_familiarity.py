"""The learner's unfamiliarity: fitted on training frames, it is ~1 on their like and
larger on frames of a kind the fit never saw."""

from pathlib import Path

import numpy as np
import pytest
import torch

from hip_learner.data import chunk_path
from hip_learner.export import save_model
from hip_learner.familiarity import Familiarity, FamiliarityConfig, fit, image_features
from hip_learner.inference import LoadedModel, familiarity_path
from hip_learner.model import ImitativeModel, ModelConfig, image_tensor

torch.set_num_threads(1)


def green_frames(rng, n):
    """Noisy green-brown ground under a pale sky: what 'training' looks like here."""
    rgb = np.empty((n, 100, 100, 3), np.uint8)
    rgb[:, :40] = (150, 170, 200)
    rgb[:, 40:] = (60, 110, 40)
    rgb = np.clip(rgb + rng.normal(0, 12, rgb.shape), 0, 255).astype(np.uint8)
    depth = np.full((n, 100, 100), 8.0, np.float32) + rng.uniform(0, 1, (n, 100, 100))
    return rgb, depth.astype(np.float32)


def magenta_wall(rng, n):
    rgb, depth = green_frames(rng, n)
    rgb[:, 20:90, 20:80] = (220, 30, 180)
    rgb[:, 20:90, 20:80:6] = (250, 250, 250)  # stripes
    depth[:, 20:90, 20:80] = 2.0
    return rgb, depth


def calibrate_batch_norm(model, rgb, depth):
    """Batch-norm statistics of one batch of frames, then eval mode: a random encoder's
    default statistics shrink its features to ~1e-10, too small to tell anything apart."""
    for m in model.modules():
        if isinstance(m, torch.nn.BatchNorm2d):
            m.momentum = 1.0
    model.train()
    with torch.no_grad():
        model.encoder(image_tensor(torch.from_numpy(rgb), torch.from_numpy(depth), ModelConfig()))
    model.eval()


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("familiarity")
    torch.manual_seed(0)
    # A 64-px encoder, as shipped: the 100-px frames are resized before its convolutions.
    model = ImitativeModel(ModelConfig(horizon=10, past=10, encoder_input=64))
    calibrate_batch_norm(model, *green_frames(np.random.default_rng(9), 32))
    meta = {"kind": "dim", "modality": "rgbd", "H": 10, "H_past": 10, "sigma": 0.01, "eta": 64.0}
    model_path = save_model(model, tmp / "dim.pt", meta)
    rng = np.random.default_rng(0)
    (tmp / "train").mkdir()
    for chunk in range(4):
        rgb, depth = green_frames(rng, 60)
        np.savez(chunk_path(tmp / "train", 0, chunk), rgb=rgb, depth=depth)
    config = FamiliarityConfig(model=str(model_path), data=str(tmp / "train"),
                               out=str(tmp / "fam.npz"), frames=200, per_chunk=50,
                               components=8)  # fmt: skip
    loaded = LoadedModel(str(model_path), "dim")
    card = fit(config, loaded)
    return loaded, Familiarity.load(tmp / "fam.npz"), card, tmp


def test_the_fit_scales_new_training_like_frames_to_about_one(setup):
    model, familiarity, card, tmp = setup
    assert card["frames_fitted"] == 100 and card["frames_for_scale"] == 100
    assert Path(tmp / "fam.json").is_file()
    assert familiarity.components.shape[0] == 8 and familiarity.layer == "pooled"
    # Frames of the training kind that neither the fit nor the scale saw: their 95th
    # percentile is about 1 (the scale is a percentile of 100 frames, so within some
    # tenths). A scale taken from the fitted frames instead gives 0.84 here.
    fresh = familiarity.unfamiliarity(image_features(model.module, *green_frames(
        np.random.default_rng(2), 200), model.config))  # fmt: skip
    assert 0.9 < np.percentile(fresh, 95) < 1.2


def test_a_novel_object_is_less_familiar_than_new_frames_of_the_training_kind(setup):
    model, familiarity, _, _ = setup
    rng = np.random.default_rng(1)
    same = familiarity.unfamiliarity(image_features(model.module, *green_frames(rng, 30),
                                                    model.config))  # fmt: skip
    novel = familiarity.unfamiliarity(image_features(model.module, *magenta_wall(rng, 30),
                                                     model.config))  # fmt: skip
    assert np.median(same) < 1.5
    assert np.min(novel) > np.percentile(same, 95)


def test_pooled_features_are_those_the_encoder_projects(setup):
    # The measure is of what the model itself sees: the image resized to its encoder's
    # input, so projecting the pooled features gives the flow's feature exactly.
    model, _, _, _ = setup
    rgb, depth = green_frames(np.random.default_rng(5), 3)
    pooled = image_features(model.module, rgb, depth, model.config)
    image = image_tensor(torch.from_numpy(rgb), torch.from_numpy(depth), model.config)
    with torch.no_grad():
        projected = model.module.encoder.project(torch.from_numpy(pooled))
        assert torch.allclose(projected, model.module.encoder(image), atol=1e-5)
    projection = image_features(model.module, rgb, depth, model.config, "projection")
    assert np.allclose(projection, model.module.encoder(image).detach().numpy(), atol=1e-6)


def test_statistics_round_trip_and_bad_files_are_named(setup, tmp_path):
    _, familiarity, _, _ = setup
    familiarity.save(tmp_path / "copy.npz", {"what": "a copy"})
    again = Familiarity.load(tmp_path / "copy.npz")
    features = np.random.default_rng(2).normal(size=(5, familiarity.mean.shape[0]))
    assert np.allclose(again.distance(features), familiarity.distance(features))
    with pytest.raises(FileNotFoundError, match="missing.npz"):
        Familiarity.load(tmp_path / "missing.npz")
    np.savez(tmp_path / "other.npz", mean=np.zeros(3))
    with pytest.raises(ValueError, match="not written by hip_learner"):
        Familiarity.load(tmp_path / "other.npz")


def test_an_unknown_feature_layer_is_refused(setup):
    model, _, _, _ = setup
    rgb, depth = green_frames(np.random.default_rng(3), 1)
    with pytest.raises(ValueError, match="feature layer 'logits'"):
        image_features(model.module, rgb, depth, model.config, "logits")


def test_a_model_uses_the_statistics_beside_it_only_if_fitted_on_it(setup, tmp_path):
    model, familiarity, _, tmp = setup
    rgb, depth = magenta_wall(np.random.default_rng(4), 1)
    # The fit wrote fam.npz, not dim_familiarity.npz: nothing beside the model yet.
    assert model.familiarity is None and "no familiarity" in model.familiarity_note
    assert np.isnan(model.unfamiliarity(rgb[0], depth[0]))
    familiarity.save(familiarity_path(tmp / "dim.pt"), {"what": "beside"})
    beside = LoadedModel(str(tmp / "dim.pt"), "dim")
    assert beside.familiarity is not None
    assert beside.unfamiliarity(rgb[0], depth[0]) == pytest.approx(
        float(familiarity.unfamiliarity(image_features(model.module, rgb, depth,
                                                       model.config))[0]), rel=1e-5)  # fmt: skip
    # Statistics of another model are not used, and the note says whose they are.
    other = tmp_path / "other.pt"
    torch.manual_seed(1)
    meta = {"kind": "dim", "modality": "rgbd", "H": 10, "H_past": 10, "sigma": 0.01, "eta": 64.0}
    save_model(ImitativeModel(ModelConfig(horizon=10, past=10)).eval(), other, meta)
    familiarity.save(familiarity_path(other), {"what": "not its own"})
    loaded = LoadedModel(str(other), "dim")
    assert loaded.familiarity is None and "was fitted on dim.pt@" in loaded.familiarity_note
