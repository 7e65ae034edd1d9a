"""Photometric augmentation of training images: the same scene in other colours.

Nothing in the training worlds varies colour or brightness, so a model trained on
them reads "green and dark" as "bush" and "yellow and striped" as "grass"; in a
world of other colours (a change of season) its density stops meaning anything.
Training on images whose colours are randomly changed, per example, teaches it
the cues that survive such a change: shape, texture, shading, depth.

Each augmented example gets, in this order, on the RGB channels in [0, 1] (depth
is never touched: a change of appearance does not move the geometry):

- a hue rotation about the grey axis (green grass may come out red or blue);
- a saturation change (towards grey or away from it);
- a per-channel gain (white balance, the colour of the light);
- a brightness gain and a contrast change about the image's mean;
- a smooth multiplicative shading field over the image (patchy light, other
  ground textures), made from a coarse random grid upsampled bilinearly;
- pixel noise.

Pure torch on a batch; the random draws come from torch's global generator, which
train.py seeds and checkpoints, so a run replays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch


@dataclass(frozen=True)
class PhotometricConfig:
    probability: float = 0.8  # share of the examples augmented; the rest stay as rendered
    hue_deg: float = 180.0  # rotation drawn in [-hue, hue]
    saturation: tuple[float, float] = (0.4, 1.6)
    channel_gain: float = 0.15  # each channel scaled by 1 + U(-g, g)
    brightness: tuple[float, float] = (0.6, 1.4)
    contrast: tuple[float, float] = (0.6, 1.4)
    shading: float = 0.3  # the shading field's amplitude (a factor in 1 +- shading)
    shading_grid: int = 4  # cells a side of the coarse grid
    noise: float = 0.02  # std of the pixel noise

    def __post_init__(self) -> None:
        if not 0.0 <= self.probability <= 1.0:
            raise ValueError(f"probability must be in [0, 1], got {self.probability}")
        for name in ("saturation", "brightness", "contrast"):
            low, high = getattr(self, name)
            if not 0.0 <= low <= high:
                raise ValueError(f"{name} must be a range 0 <= low <= high, got {(low, high)}")
        for name in ("hue_deg", "channel_gain", "shading", "noise"):
            if getattr(self, name) < 0.0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name)}")
        if self.shading_grid < 1:
            raise ValueError(f"shading_grid must be >= 1, got {self.shading_grid}")


def _uniform(n: int, low: float, high: float) -> torch.Tensor:
    return low + (high - low) * torch.rand(n)


def hue_rotation(angle: torch.Tensor) -> torch.Tensor:
    """(B,) radians -> (B, 3, 3) rotations of RGB about the grey axis (1, 1, 1)/sqrt 3
    (Rodrigues' formula): grey stays grey, hue turns by the angle."""
    k = torch.full((3,), 1.0 / math.sqrt(3.0))
    cross = torch.tensor([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    outer = torch.outer(k, k)
    c, s = angle.cos()[:, None, None], angle.sin()[:, None, None]
    return c * torch.eye(3) + s * cross + (1.0 - c) * outer


def photometric(rgb: torch.Tensor, config: PhotometricConfig) -> torch.Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> the same, with `config.probability` of the examples
    recoloured (module docstring); values clamped to [0, 1]."""
    if rgb.dim() != 4 or rgb.shape[1] != 3:
        raise ValueError(f"rgb must be (B, 3, H, W), got {tuple(rgb.shape)}")
    b, _, h, w = rgb.shape
    x = rgb.float()
    chosen = torch.rand(b) < config.probability
    hue = _uniform(b, -1.0, 1.0) * math.radians(config.hue_deg)
    x = torch.einsum("bij,bjhw->bihw", hue_rotation(hue), x)
    grey = x.mean(dim=1, keepdim=True)
    sat = _uniform(b, *config.saturation)[:, None, None, None]
    x = grey + sat * (x - grey)
    gain = 1.0 + _uniform(3 * b, -config.channel_gain, config.channel_gain).view(b, 3, 1, 1)
    x = x * gain * _uniform(b, *config.brightness)[:, None, None, None]
    mean = x.mean(dim=(1, 2, 3), keepdim=True)
    x = mean + _uniform(b, *config.contrast)[:, None, None, None] * (x - mean)
    g = config.shading_grid
    coarse = 1.0 + config.shading * (2.0 * torch.rand(b, 1, g + 1, g + 1) - 1.0)
    x = x * torch.nn.functional.interpolate(coarse, size=(h, w), mode="bilinear")
    x = (x + config.noise * torch.randn_like(x)).clamp(0.0, 1.0)
    return torch.where(chosen[:, None, None, None], x, rgb.float())
