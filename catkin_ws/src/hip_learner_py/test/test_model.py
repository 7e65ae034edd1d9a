"""The imitative model's flow, likelihood, sampling and TorchScript export."""

import math

import pytest
import torch

from hip_learner.export import ModelLoadError, load_model, save_model
from hip_learner.model import BehaviourCloning, ImitativeModel, ModelConfig, image_tensor

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def model():
    torch.manual_seed(0)
    return ImitativeModel(ModelConfig(horizon=3, past=2)).double().eval()


SMALL = ModelConfig(horizon=3, past=2)


def observation(config=SMALL, batch=1):
    g = torch.Generator().manual_seed(1)
    rgb = torch.randint(0, 256, (batch, 100, 100, 3), dtype=torch.uint8, generator=g)
    depth = 30 * torch.rand(batch, 100, 100, generator=g)
    depth[:, :10] = math.inf  # sky
    return image_tensor(rgb, depth, config).double(), torch.randn(
        batch, config.past, 2, generator=g
    ).double()


def test_image_tensor_channels_and_range():
    for modality, channels in (("rgbd", 4), ("rgb", 3), ("depth", 1)):
        image, _ = observation(ModelConfig(modality=modality, horizon=3, past=2))
        assert image.shape == (1, channels, 100, 100)
        assert image.min() >= 0 and image.max() <= 1 and torch.isfinite(image).all()


def test_flow_is_invertible(model):
    image, past = observation()
    context = model.context(image, past)
    z = torch.randn(4, 3, 2, dtype=torch.double)
    y = model.decode(z, context.expand(4, -1))
    assert torch.allclose(model.encode(y, context.expand(4, -1)), z, atol=1e-9)


def test_log_det_equals_the_autograd_jacobian(model):
    image, past = observation()
    context = model.context(image, past).detach()
    z = torch.randn(1, 3, 2, dtype=torch.double)
    decode = lambda flat: model.decode(flat.view(1, 3, 2), context).flatten()  # noqa: E731
    jacobian = torch.autograd.functional.jacobian(decode, z.flatten())
    log_det = torch.linalg.slogdet(jacobian)[1]
    y = model.decode(z, context)
    log_normal = -0.5 * (z * z).sum() - 3 * math.log(2 * math.pi)
    expected = log_normal - log_det  # change of variables
    assert model.log_prob_given_context(y, context).item() == pytest.approx(
        expected.item(), abs=1e-8
    )


def test_scoring_k_trajectories_equals_one_at_a_time(model):
    image, past = observation()
    trajectories = torch.randn(7, 3, 2, dtype=torch.double)
    batched = model.score(image, past, trajectories)
    single = torch.stack([model(image, past, t[None])[0] for t in trajectories])
    assert torch.allclose(batched, single, atol=1e-9)


def test_torchscript_export_matches_eager_and_validates_metadata(tmp_path):
    torch.manual_seed(0)
    config = ModelConfig(horizon=10, past=10)
    eager = ImitativeModel(config).eval()
    path = save_model(
        eager,
        tmp_path / "dim.pt",
        {"kind": "dim", "modality": "rgbd", "H": 10, "H_past": 10, "sigma": 0.01, "eta": 64.0},
    )
    scripted, meta = load_model(path, kind="dim", horizon=10, past=10)
    assert meta["format"] == "hip-model-v1" and meta["code_version"]
    image, past = observation(config)
    trajectories = torch.randn(200, 10, 2)
    with torch.no_grad():
        assert torch.allclose(
            scripted.score(image.float(), past.float(), trajectories),
            eager.score(image.float(), past.float(), trajectories),
            atol=1e-5,
        )
    with pytest.raises(ModelLoadError, match="H is 10, expected 12"):
        load_model(path, horizon=12)
    with pytest.raises(ModelLoadError, match="kind is 'dim', expected 'bc'"):
        load_model(path, kind="bc")
    with pytest.raises(ModelLoadError, match="does not exist"):
        load_model(tmp_path / "missing.pt")
    (tmp_path / "junk.pt").write_bytes(b"not a model")
    with pytest.raises(ModelLoadError, match="not a TorchScript model"):
        load_model(tmp_path / "junk.pt")


def test_bc_predicts_logits_per_action():
    bc = BehaviourCloning(ModelConfig(modality="rgb"), actions=20).eval()
    image, past = observation(ModelConfig(modality="rgb"))
    logits = bc(image.float(), torch.zeros(1, 10, 2), torch.tensor([[2.0, 0.0]]))
    assert logits.shape == (1, 20)
