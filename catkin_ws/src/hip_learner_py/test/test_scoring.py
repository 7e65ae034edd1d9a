import math

import numpy as np
import pytest

from hip_learner.scoring import (
    ScoringError,
    check_model_file,
    clamp_log_likelihoods,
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


def test_clamp_at_eta_and_refuse_nan():
    out = clamp_log_likelihoods(np.array([-10.0, 63.9, 64.0, 300.0]), 64.0)
    np.testing.assert_array_equal(out, np.array([-10.0, 63.9, 64.0, 64.0], dtype=np.float32))
    with pytest.raises(ScoringError, match="NaN"):
        clamp_log_likelihoods(np.array([1.0, math.nan]), 64.0)


def test_model_file_checks(tmp_path):
    with pytest.raises(ScoringError, match="does not exist"):
        check_model_file(tmp_path / "missing.pt")
    with pytest.raises(ScoringError, match="is not a file"):
        check_model_file(tmp_path)
    model = tmp_path / "m.pt"
    model.write_bytes(b"x")
    assert check_model_file(model) == model
