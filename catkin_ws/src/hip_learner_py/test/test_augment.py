"""Photometric augmentation recolours images, keeps grey grey, replays with its seed, and
enters training only where asked."""

import math

import pytest
import torch

from hip_learner.augment import PhotometricConfig, hue_rotation, photometric
from hip_learner.train import TrainConfig, loss_of


def test_a_third_of_a_turn_of_hue_turns_red_into_green_and_keeps_grey():
    rotation = hue_rotation(torch.tensor([2.0 * math.pi / 3.0]))[0]
    assert torch.allclose(
        rotation @ torch.tensor([1.0, 0.0, 0.0]), torch.tensor([0.0, 1.0, 0.0]), atol=1e-6
    )
    grey = torch.tensor([0.4, 0.4, 0.4])
    for angle in (0.3, 1.0, 2.5):
        assert torch.allclose(hue_rotation(torch.tensor([angle]))[0] @ grey, grey, atol=1e-6)


def _images(n=64, size=16):
    torch.manual_seed(1)
    green = torch.tensor([0.13, 0.3, 0.1])[None, :, None, None]
    return (green + 0.05 * torch.rand(n, 3, size, size)).clamp(0, 1)


def test_probability_zero_is_the_identity_and_one_changes_every_image():
    x = _images()
    torch.manual_seed(0)
    assert torch.equal(photometric(x, PhotometricConfig(probability=0.0)), x)
    torch.manual_seed(0)
    y = photometric(x, PhotometricConfig(probability=1.0))
    assert y.shape == x.shape and y.min() >= 0.0 and y.max() <= 1.0
    changed = (y - x).abs().flatten(1).amax(dim=1) > 0.02
    assert changed.all()


def test_recoloured_green_is_often_no_longer_green():
    torch.manual_seed(0)
    y = photometric(_images(), PhotometricConfig(probability=1.0))
    mean = y.mean(dim=(2, 3))
    green_dominant = (mean[:, 1] > mean[:, 0]) & (mean[:, 1] > mean[:, 2])
    assert 0.2 < green_dominant.float().mean() < 0.8  # hue is spread, not kept


def test_the_same_seed_gives_the_same_augmentation():
    x = _images()
    torch.manual_seed(5)
    a = photometric(x, PhotometricConfig())
    torch.manual_seed(5)
    b = photometric(x, PhotometricConfig())
    torch.manual_seed(6)
    c = photometric(x, PhotometricConfig())
    assert torch.equal(a, b) and not torch.equal(a, c)


def test_bad_configurations_are_refused_by_name():
    with pytest.raises(ValueError, match="probability"):
        PhotometricConfig(probability=1.5)
    with pytest.raises(ValueError, match="brightness"):
        PhotometricConfig(brightness=(1.2, 0.8))
    with pytest.raises(ValueError, match="rgb must be"):
        photometric(torch.zeros(2, 4, 8, 8), PhotometricConfig())


def _batch(n=4):
    torch.manual_seed(2)
    return {
        "rgb": (torch.rand(n, 100, 100, 3) * 255).to(torch.uint8),
        "depth": torch.rand(n, 100, 100) * 10,
        "past": torch.zeros(n, 10, 2),
        "future": torch.rand(n, 10, 2),
    }


class _ImageSpy(torch.nn.Module):
    """Stands in for the model to record the image a loss is computed on."""

    def forward(self, image, past, future):
        self.image = image.clone()
        return image.mean().expand(len(image))


def test_training_losses_see_augmented_images_and_validation_never_does():
    plain = TrainConfig(train="", val="", out="", channels_last=False)
    augmented = TrainConfig(train="", val="", out="", channels_last=False, photometric=1.0)
    spy, batch = _ImageSpy(), _batch()
    seen = {}
    for name, config, perturb in [
        ("validation", augmented, False),
        ("plain", plain, True),
        ("augmented", augmented, True),
    ]:
        loss_of(spy, batch, config, perturb=perturb)
        seen[name] = spy.image
    assert torch.equal(seen["validation"], seen["plain"])
    assert not torch.equal(seen["augmented"][:, :3], seen["plain"][:, :3])
    assert torch.equal(seen["augmented"][:, 3], seen["plain"][:, 3])  # depth untouched
