"""ROS-free core of the trajectory scoring service: request checks and clamping.

The service answers one log-likelihood per trajectory; every way a request or
the model can be unusable has its own message, so the caller can log why it
drove on the costmap alone.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from hip_learner.frames import to_robot_frame


class ScoringError(ValueError):
    """A request that cannot be scored; the message says why."""


# m from the robot: no 2-s trajectory reaches this far; farther positions are a bad
# request, and the flow would give them -inf, not the real score the service promises.
MAX_COORDINATE = 1000.0


def trajectories_from_request(
    positions: Sequence[float],
    num_trajectories: int,
    horizon: int,
    model_horizon: int | None = None,
) -> np.ndarray:
    """Checks a flat K*H*2 request and returns it as a (K, H, 2) float32 array."""
    if num_trajectories <= 0:
        raise ScoringError(f"num_trajectories must be positive, got {num_trajectories}")
    if horizon <= 0:
        raise ScoringError(f"horizon must be positive, got {horizon}")
    if model_horizon is not None and horizon != model_horizon:
        raise ScoringError(f"horizon is {horizon} but the model predicts {model_horizon} positions")
    expected = num_trajectories * horizon * 2
    if len(positions) != expected:
        raise ScoringError(
            f"positions has {len(positions)} values, expected K*H*2 = {expected} "
            f"(K={num_trajectories}, H={horizon})"
        )
    trajectories = np.asarray(positions, dtype=np.float32).reshape(num_trajectories, horizon, 2)
    finite = np.isfinite(trajectories).all(axis=(1, 2))
    if not finite.all():
        bad = np.flatnonzero(~finite)
        raise ScoringError(
            f"positions contain NaN or inf in {bad.size} trajectories (first: index {bad[0]})"
        )
    near = (np.abs(trajectories) <= MAX_COORDINATE).all(axis=(1, 2))
    if not near.all():
        bad = np.flatnonzero(~near)
        raise ScoringError(
            f"positions farther than {MAX_COORDINATE:.0f} m from the robot in {bad.size} "
            f"trajectories (first: index {bad[0]})"
        )
    return trajectories


def clamp_log_likelihoods(log_likelihoods: np.ndarray, eta: float) -> np.ndarray:
    """Clamps log q from above at eta, the sigma-induced bound (paper Table I).

    A NaN or -inf from the model is an error, not a score.
    """
    values = np.asarray(log_likelihoods, dtype=np.float32)
    if np.isnan(values).any():
        raise ScoringError("the model produced NaN log-likelihoods")
    if np.isneginf(values).any():
        raise ScoringError("the model produced -inf log-likelihoods")
    return np.minimum(values, np.float32(eta))


class PoseHistory:
    """The robot's recent odometry poses at 5 Hz, for the model's past positions.

    Poses arrive at any rate; one is kept every `step` seconds. `past(n)` gives
    the n kept positions before the latest pose in the robot frame of the latest
    pose, oldest first, padded with the oldest when fewer exist (the robot is
    taken to have stood there).
    """

    def __init__(self, step: float = 0.2, keep: int = 50):
        self.step = step
        self.keep = keep
        self.kept: list[tuple[float, float, float, float]] = []  # (t, x, y, yaw)
        self.latest: tuple[float, float, float, float] | None = None

    def add(self, t: float, x: float, y: float, yaw: float) -> None:
        if self.latest is not None and t < self.latest[0]:
            self.kept.clear()  # time went backwards: a reset or a new episode
        self.latest = (t, x, y, yaw)
        if not self.kept or t >= self.kept[-1][0] + self.step - 1e-6:
            self.kept.append(self.latest)
            del self.kept[: -self.keep]

    def past(self, n: int) -> np.ndarray:
        if self.latest is None:
            raise ScoringError("no odometry received yet")
        t, x, y, yaw = self.latest
        before = [p for p in self.kept if p[0] < t - 1e-6][-n:]
        if not before:
            before = [self.latest]
        before = [before[0]] * (n - len(before)) + before
        xy = np.array([[p[1], p[2]] for p in before])
        return to_robot_frame(xy, (x, y, yaw)).astype(np.float32)


def image_arrays(rgb_msg, depth_msg, width: int = 100, height: int = 100):
    """sensor_msgs/Image colour and depth -> numpy (height, width, 3) uint8 and metres float32.

    Colour: rgb8, bgr8, rgba8 or bgra8; depth: 32FC1 (metres) or 16UC1 (millimetres,
    as RealSense drivers publish; 0 = no return). Other sizes than the model's are
    resampled to it by nearest neighbour (a real camera also differs from the
    simulated one in field of view: the model saw 100 degrees).
    """
    channels = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4}
    for name, msg in (("colour", rgb_msg), ("depth", depth_msg)):
        if msg.width == 0 or msg.height == 0:
            raise ScoringError(f"{name} image is {msg.width}x{msg.height}: no pixels")
    if rgb_msg.encoding not in channels:
        raise ScoringError(
            f"colour image encoding is {rgb_msg.encoding}, expected one of {', '.join(channels)}"
        )
    if depth_msg.encoding not in ("32FC1", "16UC1"):
        raise ScoringError(f"depth image encoding is {depth_msg.encoding}, expected 32FC1 or 16UC1")
    n = channels[rgb_msg.encoding]
    rgb = _pixels(rgb_msg, np.uint8, n).reshape(rgb_msg.height, rgb_msg.width, n)[..., :3]
    if rgb_msg.encoding.startswith("bgr"):
        rgb = rgb[..., ::-1]
    if depth_msg.encoding == "32FC1":
        depth = _pixels(depth_msg, np.float32, 1).reshape(depth_msg.height, depth_msg.width)
    else:
        raw = _pixels(depth_msg, np.uint16, 1).reshape(depth_msg.height, depth_msg.width)
        depth = np.where(raw == 0, np.inf, raw.astype(np.float32) / 1000.0).astype(np.float32)
    return _resample(rgb, height, width), _resample(depth, height, width)


def _pixels(msg, dtype, channels: int) -> np.ndarray:
    """The pixels of an Image message without row padding, in host byte order."""
    row = msg.width * channels * np.dtype(dtype).itemsize
    if msg.step < row or len(msg.data) < msg.step * msg.height:
        raise ScoringError(
            f"{msg.encoding} image of {msg.width}x{msg.height} has step {msg.step} and "
            f"{len(msg.data)} bytes: too few"
        )
    data = np.frombuffer(msg.data, dtype=np.uint8).reshape(msg.height, msg.step)[:, :row]
    pixels = np.ascontiguousarray(data).view(dtype)
    if bool(msg.is_bigendian) == np.little_endian:  # not in host order
        pixels = pixels.byteswap()
    return pixels


def _resample(image: np.ndarray, height: int, width: int) -> np.ndarray:
    if image.shape[:2] == (height, width):
        return image
    rows = (np.arange(height) * image.shape[0]) // height
    cols = (np.arange(width) * image.shape[1]) // width
    return np.ascontiguousarray(image[rows][:, cols])


def goal_within(goal: Sequence[float], max_distance: float) -> np.ndarray:
    """The BC model's goal: (x, y) in the robot frame, brought to at most max_distance.

    BC was trained with goals 2 s ahead (the sequence's last future position); a
    far goal keeps its direction at the trained distance.
    """
    g = np.asarray(goal, dtype=np.float32)
    if g.shape != (2,) or not np.isfinite(g).all():
        raise ScoringError(f"goal must be two finite numbers, got {list(goal)}")
    if max_distance <= 0:
        raise ScoringError(f"goal_distance must be positive, got {max_distance}")
    distance = float(np.hypot(g[0], g[1]))
    return g if distance <= max_distance else (g * (max_distance / distance)).astype(np.float32)


def control_from_logits(logits: np.ndarray, actions) -> tuple[int, float, tuple[float, float]]:
    """The most likely action of BC logits: (index, probability, (v, w)).

    `actions` is the model's action table (metadata "actions": one (v, w) per logit).
    """
    logits = np.asarray(logits, dtype=np.float64)
    if not np.isfinite(logits).all():
        raise ScoringError("the model produced non-finite logits")
    if actions is None or len(actions) != len(logits):
        raise ScoringError(
            f"the model has {len(logits)} logits but its metadata lists "
            f"{0 if actions is None else len(actions)} actions"
        )
    index = int(np.argmax(logits))
    p = np.exp(logits - logits.max())
    v, w = actions[index]
    return index, float(p[index] / p.sum()), (float(v), float(w))
