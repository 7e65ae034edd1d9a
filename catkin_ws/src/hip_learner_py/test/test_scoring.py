import math
from types import SimpleNamespace

import numpy as np
import pytest

from hip_learner.scoring import (
    PoseHistory,
    ScoringError,
    clamp_log_likelihoods,
    control_from_logits,
    goal_within,
    image_arrays,
    trajectories_from_request,
)


def test_flat_request_becomes_k_h_2_in_order():
    k, h = 4, 10
    flat = np.arange(k * h * 2, dtype=np.float32)
    trajectories = trajectories_from_request(flat.tolist(), k, h)
    assert trajectories.shape == (k, h, 2)
    assert trajectories.dtype == np.float32
    # row-major [k][h][x, y]
    assert trajectories[2, 3, 0] == flat[2 * h * 2 + 3 * 2]
    assert trajectories[2, 3, 1] == flat[2 * h * 2 + 3 * 2 + 1]


@pytest.mark.parametrize(
    ("length", "k", "h", "needle"),
    [
        (7, 200, 10, "expected K*H*2 = 4000"),
        (0, 0, 10, "num_trajectories must be positive"),
        (20, 1, 0, "horizon must be positive"),
    ],
)
def test_bad_shapes_are_named(length, k, h, needle):
    with pytest.raises(ScoringError, match=needle.replace("*", r"\*")):
        trajectories_from_request([0.0] * length, k, h)


def test_horizon_must_match_model():
    with pytest.raises(ScoringError, match="horizon is 8 but the model predicts 10"):
        trajectories_from_request([0.0] * 16, 1, 8, model_horizon=10)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_positions_name_the_trajectory(bad):
    values = [0.0] * (5 * 10 * 2)
    values[3 * 20 + 7] = bad
    with pytest.raises(ScoringError, match="1 trajectories \\(first: index 3\\)"):
        trajectories_from_request(values, 5, 10)


def test_far_positions_are_refused_not_scored_minus_inf():
    values = [0.0] * (3 * 10 * 2)
    values[2 * 20 + 5] = 1e30
    with pytest.raises(
        ScoringError, match="farther than 1000 m .* 1 trajectories \\(first: index 2\\)"
    ):
        trajectories_from_request(values, 3, 10)
    values[2 * 20 + 5] = 999.0  # far, but a position: scored
    assert trajectories_from_request(values, 3, 10).shape == (3, 10, 2)


def test_clamp_at_eta_and_refuse_nan():
    out = clamp_log_likelihoods(np.array([-10.0, 63.9, 64.0, 300.0]), 64.0)
    np.testing.assert_array_equal(out, np.array([-10.0, 63.9, 64.0, 64.0], dtype=np.float32))
    with pytest.raises(ScoringError, match="NaN"):
        clamp_log_likelihoods(np.array([1.0, math.nan]), 64.0)
    with pytest.raises(ScoringError, match="-inf"):
        clamp_log_likelihoods(np.array([1.0, -math.inf]), 64.0)


def test_pose_history_gives_past_positions_in_the_robot_frame():
    history = PoseHistory(step=0.2)
    # Driving along +y at 1 m/s, facing +y, odometry at 30 Hz for 3 s.
    for k in range(91):
        t = k / 30
        history.add(t, 5.0, t, math.pi / 2)
    past = history.past(10)
    assert past.shape == (10, 2)
    # 0.2 s apart, behind the robot (negative x in its frame), oldest first.
    np.testing.assert_allclose(past[:, 0], -0.2 * np.arange(10, 0, -1), atol=1e-5)
    np.testing.assert_allclose(past[:, 1], 0.0, atol=1e-5)


def test_pose_history_pads_and_resets():
    history = PoseHistory()
    with pytest.raises(ScoringError, match="no odometry"):
        history.past(10)
    history.add(1.0, 2.0, 0.0, 0.0)
    np.testing.assert_allclose(history.past(10), 0.0)  # standing still since the start
    history.add(1.2, 2.2, 0.0, 0.0)
    history.add(0.1, 0.0, 0.0, 0.0)  # time went back: a new episode
    np.testing.assert_allclose(history.past(3), 0.0)


def test_bc_goal_keeps_near_goals_and_brings_far_ones_to_the_trained_distance():
    np.testing.assert_allclose(goal_within((1.0, 0.5), 2.0), [1.0, 0.5])
    np.testing.assert_allclose(goal_within((12.0, -9.0), 2.0), [1.6, -1.2], rtol=1e-6)
    with pytest.raises(ScoringError, match="two finite numbers"):
        goal_within((np.nan, 0.0), 2.0)
    with pytest.raises(ScoringError, match="goal_distance must be positive"):
        goal_within((1.0, 0.0), 0.0)


def test_bc_control_is_the_most_likely_action():
    actions = [[0.25, 0.0], [1.0, 0.75], [0.5, -1.5]]
    index, probability, control = control_from_logits(np.array([0.0, 2.0, 1.0]), actions)
    assert (index, control) == (1, (1.0, 0.75))
    assert probability == pytest.approx(np.exp(2) / (1 + np.exp(1) + np.exp(2)))
    with pytest.raises(ScoringError, match="3 logits but its metadata lists 2 actions"):
        control_from_logits(np.zeros(3), actions[:2])
    with pytest.raises(ScoringError, match="non-finite"):
        control_from_logits(np.array([0.0, np.inf, 1.0]), actions)


def _image(encoding, pixels: np.ndarray, pad: int = 0):
    height, width = pixels.shape[:2]
    rows = pixels.reshape(height, -1).view(np.uint8)
    data = np.concatenate([rows, np.zeros((height, pad), np.uint8)], axis=1).tobytes()
    return SimpleNamespace(
        encoding=encoding,
        width=width,
        height=height,
        step=rows.shape[1] + pad,
        is_bigendian=0,
        data=data,
    )


def test_camera_images_of_a_real_robot_become_the_models_input():
    # A 200 x 160 bgr8 frame with padded rows and a 16UC1 depth in millimetres.
    bgr = np.zeros((160, 200, 3), np.uint8)
    bgr[..., 0] = 255  # blue
    bgr[:80, :, 2] = 7
    depth_mm = np.full((160, 200), 2500, np.uint16)
    depth_mm[:, :100] = 0  # no return
    rgb, depth = image_arrays(_image("bgr8", bgr, pad=8), _image("16UC1", depth_mm))
    assert rgb.shape == (100, 100, 3) and depth.shape == (100, 100)
    assert (rgb[..., 2] == 255).all() and rgb[0, 0, 0] == 7 and rgb[99, 0, 0] == 0
    assert np.isinf(depth[:, :50]).all() and np.allclose(depth[:, 50:], 2.5)
    # The simulator's own format passes unchanged.
    same = np.random.default_rng(0).random((100, 100), dtype=np.float32)
    colour = np.random.default_rng(1).integers(0, 255, (100, 100, 3), dtype=np.uint8)
    rgb, depth = image_arrays(_image("rgb8", colour), _image("32FC1", same))
    assert np.array_equal(rgb, colour) and np.array_equal(depth, same)


def test_unusable_images_are_named():
    colour = np.zeros((100, 100, 3), np.uint8)
    depth = np.zeros((100, 100), np.float32)
    with pytest.raises(ScoringError, match="colour image encoding is mono8"):
        image_arrays(_image("mono8", colour), _image("32FC1", depth))
    with pytest.raises(ScoringError, match="depth image encoding is 8UC1"):
        image_arrays(_image("rgb8", colour), _image("8UC1", depth))

    def empty(encoding):
        return SimpleNamespace(
            encoding=encoding, width=0, height=0, step=0, is_bigendian=0, data=b""
        )

    with pytest.raises(ScoringError, match="colour image is 0x0: no pixels"):
        image_arrays(empty("rgb8"), _image("32FC1", depth))
    with pytest.raises(ScoringError, match="depth image is 0x0"):
        image_arrays(_image("rgb8", colour), empty("32FC1"))
    short = _image("rgb8", colour)
    short.data = short.data[:-300]
    with pytest.raises(ScoringError, match="too few"):
        image_arrays(short, _image("32FC1", depth))
