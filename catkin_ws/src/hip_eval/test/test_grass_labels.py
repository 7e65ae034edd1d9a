"""The grass classifier's self-supervised labels: what the robot drove over, what it bumped."""

import numpy as np
import pytest

from hip_eval.grass_labels import _cell_keys, bumped, contact_directions, driven_over

RES = 0.1


def key(x, y):
    return int(_cell_keys(np.array([[x, y]]), RES)[0])


def test_cells_under_the_body_are_driven_over_unless_a_contact_was_near():
    path = np.stack([np.arange(0, 3.01, 0.1), np.zeros(31)], 1)  # 1 m/s along x
    times = np.arange(31) * 0.1
    over = driven_over(path, times, [], RES)
    assert key(1.55, 0.05) in over and key(1.55, 0.35) in over  # under the body
    assert key(1.55, 0.65) not in over  # beside it (the body is 0.90 m wide)
    assert key(4.05, 0.05) not in over  # ahead of where it stopped
    # A bump at t = 1.5 s: the steps within 1 s of it label nothing (x in 0.5..2.5).
    quiet = driven_over(path, times, [1.5], RES)
    assert key(1.55, 0.05) not in quiet and key(0.05, 0.05) in quiet and key(3.05, 0.05) in quiet


def test_a_bump_labels_the_ring_around_the_body_not_under_it():
    ring = bumped([(0.0, 0.0, 0.0, 0)], RES)
    assert key(0.65, 0.05) in ring  # just ahead of the 0.99 m body
    assert key(0.05, 0.55) in ring  # beside it
    assert key(0.05, 0.05) not in ring  # under it
    assert key(1.05, 0.05) not in ring  # beyond the 0.25 m ring


def test_a_bump_driving_forward_labels_ahead_of_the_body_and_reversing_behind_it():
    path = np.stack([np.arange(0, 2.01, 0.1), np.zeros(21)], 1)
    times = np.arange(21) * 0.1
    (forward,) = contact_directions(path, times, [(2.0, 2.0, 0.0, 0.0)])
    (backward,) = contact_directions(path[::-1], times, [(2.0, 0.0, 0.0, 0.0)])
    assert forward[3] == 1 and backward[3] == -1
    ahead = bumped([forward], RES)
    assert key(2.65, 0.05) in ahead and key(1.35, 0.05) not in ahead
    assert key(2.05, 0.55) not in ahead  # beside it
    behind = bumped([backward], RES)
    assert key(-0.65, 0.05) in behind and key(0.65, 0.05) not in behind


def test_a_costmap_variant_names_its_grass_classifier_and_threshold():
    from hip_eval.episode import grass_classifier

    assert grass_classifier("no_grass") is None and grass_classifier("paper") is None
    own = grass_classifier("grass_classifier")  # the model's own threshold
    assert 0 < own.threshold < 1 and own.range == 8.0
    shipped = grass_classifier("")  # the 95 % threshold
    assert shipped.threshold > own.threshold  # fewer rigid cells kept: more freed
    assert grass_classifier("grass_classifier+grass_threshold_95").threshold == shipped.threshold


def test_a_label_folder_holds_one_range(tmp_path):
    from hip_eval.grass_labels import RANGE, _check_range, folder_range

    assert folder_range(tmp_path) == RANGE  # a folder from before ranges were written
    _check_range(tmp_path, 16.0)
    assert folder_range(tmp_path) == 16.0
    _check_range(tmp_path, 16.0)  # resuming
    with pytest.raises(ValueError, match="within 16.0 m, not 8.0 m"):
        _check_range(tmp_path, 8.0)


def test_cleaning_keeps_a_bumps_rigid_looking_cells_and_drops_the_grass_beside_them():
    from hip_eval.grass_labels import clean

    # 10 episodes; in each, driven-over grass (feature 0 low), and one bump whose ring
    # held 4 cells of the part (feature 0 high) and 6 of grass beside it, all labelled
    # rigid. Trees fitted on the other episodes see the part's cells as the rigid ones.
    rng = np.random.default_rng(0)
    xs, ys, bumps, truth = [], [], [], []
    for episode in range(10):
        grass = rng.normal(0.0, 0.3, (60, 20))
        part = rng.normal(3.0, 0.3, (4, 20))
        beside = rng.normal(0.0, 0.3, (6, 20))
        xs += [grass, part, beside]
        ys += [np.zeros(60, np.int8), np.ones(10, np.int8)]
        bumps += [np.stack([np.full(70, episode), [-1] * 60 + [0] * 10], 1)]
        truth += [np.zeros(60), np.ones(4), np.zeros(6)]
    x, y = np.concatenate(xs).astype(np.float32), np.concatenate(ys)
    bump, truth = np.concatenate(bumps).astype(np.int32), np.concatenate(truth)
    cleaned = clean(x, y, bump, keep=0.5)
    assert (cleaned[truth == 1] == 1).all()  # the part's cells stay rigid
    assert (cleaned[(y == 1) & (truth == 0)] == -1).mean() > 0.9  # the grass beside: dropped
    assert (cleaned[y == 0] == 0).all()  # driven over: untouched
    with pytest.raises(ValueError, match="without their bump"):
        clean(x, y, np.stack([bump[:, 0], np.full(len(y), -1)], 1), keep=0.5)
    with pytest.raises(ValueError, match="keep must be"):
        clean(x, y, bump, keep=0.0)
