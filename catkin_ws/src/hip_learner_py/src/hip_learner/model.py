"""The Deep Imitative Model q(tau | o) and the Behaviour Cloning baseline: pure torch.

The imitative model (Rhinehart et al., "Deep Imitative Models"; paper section III,
"Implementing learned costs") is an autoregressive affine flow over the H future
positions in the robot frame:

    y_h = y_{h-1} + mu_h + sigma_h * z_h,   z_h ~ N(0, I),   y_0 = 0,

where mu_h and sigma_h come from a GRU over the previous positions, conditioned
on a context of a MobileNetV2 encoding of one RGB-D image and the H_past past
positions. The map z -> y is triangular, so the log-likelihood is exact:

    log q(y) = sum_h [ log N(z_h; 0, I) - sum log sigma_h ].

Scales have a floor (`min_scale`) and their logs are summed, never multiplied.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import torch
import torchvision
from torch import nn

MODALITY_CHANNELS = {"rgbd": 4, "rgb": 3, "depth": 1}


@dataclass(frozen=True)
class ModelConfig:
    modality: str = "rgbd"  # rgbd | rgb | depth
    horizon: int = 10  # H future positions (5 Hz)
    past: int = 10  # H_past past positions
    feature: int = 64  # image feature size
    hidden: int = 64  # GRU size
    min_scale: float = 1e-3  # m, floor of sigma_h
    depth_max: float = 30.0  # m: depth enters as depth / depth_max, clamped to [0, 1]
    encoder_width: float = 1.0  # MobileNetV2's width multiplier (1.0: the paper's network)
    encoder_input: int = 100  # px: the encoder sees the 100 x 100 image area-resized to this

    def __post_init__(self) -> None:
        if self.modality not in MODALITY_CHANNELS:
            raise ValueError(
                f"modality must be one of {sorted(MODALITY_CHANNELS)}, got {self.modality!r}"
            )

    @property
    def channels(self) -> int:
        return MODALITY_CHANNELS[self.modality]

    def to_dict(self) -> dict:
        return asdict(self)


def image_tensor(rgb: torch.Tensor, depth: torch.Tensor, config: ModelConfig) -> torch.Tensor:
    """(B, 100, 100, 3) uint8 RGB and (B, 100, 100) depth in m -> (B, C, 100, 100) in [0, 1].

    Non-finite depth (nothing within range) becomes 1, i.e. depth_max.
    """
    parts = []
    if config.modality in ("rgbd", "rgb"):
        parts.append(rgb.permute(0, 3, 1, 2).float() / 255.0)
    if config.modality in ("rgbd", "depth"):
        d = depth.float()
        d = torch.where(torch.isfinite(d), d, torch.full_like(d, config.depth_max))
        parts.append((d / config.depth_max).clamp(0.0, 1.0).unsqueeze(1))
    return torch.cat(parts, dim=1)


class ImageEncoder(nn.Module):
    """torchvision MobileNetV2 (random init: no downloads) with a C-channel first convolution.

    The [0, 1] image is standardised per channel, (x - mean) / std, with the
    training data's statistics (train.image_statistics) kept as buffers: they
    travel in the state dict and the TorchScript file, so callers keep passing
    image_tensor's [0, 1] values. Until set they are 0 and 1 (no change).
    """

    def __init__(self, channels: int, feature: int, width: float = 1.0, size: int = 100):
        super().__init__()
        self.size = size
        self.register_buffer("mean", torch.zeros(1, channels, 1, 1))
        self.register_buffer("std", torch.ones(1, channels, 1, 1))
        net = torchvision.models.mobilenet_v2(weights=None, width_mult=width)
        first = net.features[0][0]
        net.features[0][0] = nn.Conv2d(
            channels, first.out_channels, first.kernel_size, first.stride, first.padding, bias=False
        )
        self.features = net.features
        self.project = nn.Linear(net.last_channel, feature)

    def set_statistics(self, mean: list[float], std: list[float]) -> None:
        self.mean.copy_(torch.tensor(mean).view_as(self.mean))
        self.std.copy_(torch.tensor(std).view_as(self.std))

    def forward(self, image: torch.Tensor) -> torch.Tensor:
        x = self.features(encoder_input(image, self.mean, self.std, self.size))
        return self.project(x.mean(dim=(2, 3)))


def encoder_input(
    image: torch.Tensor, mean: torch.Tensor, std: torch.Tensor, size: int
) -> torch.Tensor:
    """What ImageEncoder's convolutions see: the [0, 1] image standardised, then
    area-resized (an average) to size x size."""
    x = (image - mean) / std
    if x.shape[-1] != size or x.shape[-2] != size:
        x = nn.functional.adaptive_avg_pool2d(x, [size, size])
    return x


def pooled_features(encoder, image: torch.Tensor) -> torch.Tensor:
    """An ImageEncoder's (or its TorchScript copy's) convolutional features averaged over
    the image, (B, F): what its projection maps to the flow's feature."""
    x = encoder.features(encoder_input(image, encoder.mean, encoder.std, encoder.size))
    return x.mean(dim=(2, 3))


class ImitativeModel(nn.Module):
    def __init__(self, config: ModelConfig):
        super().__init__()
        self.horizon = config.horizon
        self.past = config.past
        self.min_scale = config.min_scale
        self.encoder = ImageEncoder(
            config.channels, config.feature, config.encoder_width, config.encoder_input
        )
        self.past_net = nn.Sequential(nn.Linear(2 * config.past, 64), nn.ReLU(), nn.Linear(64, 64))
        context = config.feature + 64
        self.init_hidden = nn.Linear(context, config.hidden)
        self.cell = nn.GRUCell(4, config.hidden)  # input: previous position and step
        # Per step: 2 for the location, 2 for the scale (x and y each: the head's size is
        # 4 per step, not the horizon).
        self.head = nn.Sequential(
            nn.Linear(config.hidden + context, 64), nn.ReLU(), nn.Linear(64, 4)
        )

    def context(self, image: torch.Tensor, past: torch.Tensor) -> torch.Tensor:
        """(B, C, H, W) image in [0, 1] and (B, H_past, 2) past positions -> (B, context)."""
        return torch.cat([self.encoder(image), self.past_net(past.flatten(1))], dim=1)

    def _step(self, hidden: torch.Tensor, context: torch.Tensor):
        out = self.head(torch.cat([hidden, context], dim=1))
        mu = out[:, :2]
        scale = nn.functional.softplus(out[:, 2:]) + self.min_scale
        return mu, scale

    def log_prob_given_context(self, future: torch.Tensor, context: torch.Tensor) -> torch.Tensor:
        """Exact log q of (B, H, 2) futures given (B, context); nats, shape (B,)."""
        z, log_scale = self._invert(future, context)
        log_normal = -0.5 * (z * z).sum(dim=(1, 2)) - self.horizon * math.log(2 * math.pi)
        return log_normal - log_scale

    def forward(
        self, image: torch.Tensor, past: torch.Tensor, future: torch.Tensor
    ) -> torch.Tensor:
        return self.log_prob_given_context(future, self.context(image, past))

    @torch.jit.export
    def score(
        self, image: torch.Tensor, past: torch.Tensor, trajectories: torch.Tensor
    ) -> torch.Tensor:
        """log q of K trajectories (K, H, 2) for one observation, the image encoded once."""
        context = self.context(image, past)  # (1, context)
        return self.log_prob_given_context(trajectories, context.expand(trajectories.shape[0], -1))

    def decode(self, z: torch.Tensor, context: torch.Tensor) -> torch.Tensor:
        """The flow: noise (B, H, 2) -> trajectories (B, H, 2) given (B, context)."""
        hidden = torch.tanh(self.init_hidden(context))
        previous = torch.zeros_like(z[:, 0])
        step = torch.zeros_like(previous)
        out = []
        for h in range(self.horizon):
            hidden = self.cell(torch.cat([previous, step], dim=1), hidden)
            mu, scale = self._step(hidden, context)
            position = previous + mu + scale * z[:, h]
            step = position - previous
            previous = position
            out.append(position)
        return torch.stack(out, dim=1)

    def encode(self, future: torch.Tensor, context: torch.Tensor) -> torch.Tensor:
        """The inverse: trajectories (B, H, 2) -> noise (B, H, 2) given (B, context)."""
        return self._invert(future, context)[0]

    def _invert(self, future: torch.Tensor, context: torch.Tensor):
        """Noise (B, H, 2) of the futures and the sum of their log scales (B,)."""
        hidden = torch.tanh(self.init_hidden(context))
        previous = torch.zeros_like(future[:, 0])
        step = torch.zeros_like(previous)
        zs = []
        log_scale = torch.zeros(future.shape[0], dtype=future.dtype, device=future.device)
        for h in range(self.horizon):
            hidden = self.cell(torch.cat([previous, step], dim=1), hidden)
            mu, scale = self._step(hidden, context)
            zs.append((future[:, h] - previous - mu) / scale)
            log_scale = log_scale + scale.log().sum(1)
            step = future[:, h] - previous
            previous = future[:, h]
        return torch.stack(zs, dim=1), log_scale

    @torch.jit.export
    def sample(self, image: torch.Tensor, past: torch.Tensor, n: int) -> torch.Tensor:
        """n trajectories (n, H, 2) drawn from q for one observation."""
        context = self.context(image, past).expand(n, -1)
        z = torch.randn(n, self.horizon, 2, dtype=context.dtype, device=context.device)
        return self.decode(z, context)


class BehaviourCloning(nn.Module):
    """Goal-conditioned BC: the same encoder, (image, past, goal) -> logits over the actions."""

    def __init__(self, config: ModelConfig, actions: int):
        super().__init__()
        self.encoder = ImageEncoder(
            config.channels, config.feature, config.encoder_width, config.encoder_input
        )
        self.past_net = nn.Sequential(nn.Linear(2 * config.past, 64), nn.ReLU(), nn.Linear(64, 64))
        self.head = nn.Sequential(
            nn.Linear(config.feature + 64 + 2, 128), nn.ReLU(), nn.Linear(128, actions)
        )

    def forward(self, image: torch.Tensor, past: torch.Tensor, goal: torch.Tensor) -> torch.Tensor:
        features = torch.cat([self.encoder(image), self.past_net(past.flatten(1)), goal], dim=1)
        return self.head(features)
