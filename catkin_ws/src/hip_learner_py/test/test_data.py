"""The collector: robot-frame examples, and the sequence into a collision dropped."""

from pathlib import Path

import numpy as np
import pytest

import husky_sim
from hip_learner import dataset
from hip_learner.data import (
    H_PAST,
    STEP_S,
    ActionSpace,
    CollectorConfig,
    H,
    action_weights,
    collect,
    episode_examples,
    facing_objects,
    facing_start,
    future_contacts,
    run_episode,
)

BRINGUP = Path(__file__).resolve().parents[2] / "hip_bringup"
TINY = str(BRINGUP / "worlds" / "tiny.yaml")


def test_action_space_file_is_strict(tmp_path):
    space = ActionSpace.load(BRINGUP / "config" / "action_space.yaml")
    assert space.actions().shape == (len(space.speeds) * len(space.yaw_rates), 2)
    bad = tmp_path / "a.yaml"
    bad.write_text("speeds: [1]\nyaw_rates: [0]\nhold_frames: [5, 9]\nspeed: 3\n")
    with pytest.raises(ValueError, match="unknown keys \\['speed'\\]"):
        ActionSpace.load(bad)


def _drive_into_the_bush(tmp_path, **settings):
    """Straight ahead at 1 m/s into tiny.yaml's bush at (4, 0) from (-6, 0)."""
    forward = tmp_path / "forward.yaml"
    forward.write_text("speeds: [1.0]\nyaw_rates: [0.0]\nhold_frames: [30, 30]\n")
    config = CollectorConfig(world=TINY, action_space=str(forward), out=str(tmp_path),
                             yaw_weights=(1.0,), speed_weights=None, **settings)  # fmt: skip
    sim = husky_sim.Simulator(TINY)
    samples, keep, end = run_episode(
        sim, np.random.default_rng(0), ActionSpace.load(forward), config, start=(-6.0, 0.0, 0.0)
    )
    return config, sim, samples, keep, end


def test_the_drive_into_a_bush_is_dropped(tmp_path):
    # With the paper's heuristics: contact after ~9 s, stuck 4 s later; the 8 s before the
    # stuck event are removed.
    _, sim, samples, keep, end = _drive_into_the_bush(tmp_path, labels="heuristics")
    assert end == "stuck"
    stuck_time = sim.time
    assert samples[keep - 1]["time"] <= stuck_time - 8.0 < samples[keep]["time"]
    examples = episode_examples(samples, keep)
    assert len(examples) == keep - H_PAST - H
    # Every kept future is free driving straight ahead (0.7-1 m/s: the grass slows it).
    for e in examples:
        assert e["future"].shape == (H, 2) and e["past"].shape == (H_PAST, 2)
        np.testing.assert_allclose(e["future"][:, 1], 0.0, atol=0.02)
        assert e["future"][-1, 0] > 1.3
    # ... and none of them comes near the bush: its surface at x = 3.5, the robot's front
    # 0.49 m ahead of base_link; odometry starts at the start, x = -6.
    last_x = -6.0 + samples[keep - 1 + H]["pose"][0]
    assert last_x + 0.49 < 3.5 - 1.0


def test_with_ground_truth_the_contact_ends_it_and_no_kept_future_touches(tmp_path):
    # The same drive with the simulator's contacts: the episode ends at the touch, and
    # exactly the examples whose future + 1 s margin holds no contact are kept.
    config, sim, samples, keep, end = _drive_into_the_bush(tmp_path)
    assert config.labels == "ground_truth"
    assert end == "contact"
    touched = [k for k, s in enumerate(samples) if s["contact"]]
    assert touched == [len(samples) - 1]  # the episode ends on its first touch
    margin_steps = round(config.contact_margin / STEP_S)
    assert keep == touched[0] - margin_steps + 1
    flags = future_contacts(samples, config.contact_margin)
    examples = episode_examples(samples, keep)
    assert not flags[H_PAST : H_PAST + len(examples)].any()  # none kept touches
    assert flags[H_PAST + len(examples)]  # the next one would have
    # The robot's front (0.49 m) is still a margin's 1 m/s short of the bush at x = 3.5.
    last_x = -6.0 + samples[keep - 1]["pose"][0]
    assert last_x + 0.49 < 3.5 - 0.9
    # Each example carries the simulator's true map pose (odometry starts at the start).
    for k, e in enumerate(examples):
        x, y, yaw = samples[H_PAST + k]["pose"]
        np.testing.assert_allclose(e["map_pose"], (-6.0 + x, y, yaw), atol=0.05)


def test_facing_starts_face_an_object_from_one_to_four_metres(tmp_path):
    sim = husky_sim.Simulator(TINY)
    objects = facing_objects(sim)
    config = CollectorConfig(world=TINY, action_space="", out=str(tmp_path))
    rng = np.random.default_rng(3)
    for _ in range(20):
        x, y, yaw = facing_start(sim, objects, rng, config)
        ahead = np.array([np.cos(yaw), np.sin(yaw)])
        rel = objects[:, :2] - [x, y]
        gap = np.linalg.norm(rel, axis=1) - objects[:, 2]
        along = rel @ ahead
        # Some object lies 1-4 m away within the 0.3 rad the heading may deviate by.
        assert np.any((gap >= 1.0 - 1e-9) & (gap <= 4.0 + 1e-9)
                      & (along >= np.cos(0.3) * np.linalg.norm(rel, axis=1) - 1e-9))  # fmt: skip
        assert sim.rigid_clearance(x, y) >= 0.7


def test_speed_and_yaw_weights_multiply():
    space = ActionSpace((0.5, 1.0), (-1.0, 0.0, 1.0), (15, 30))
    config = CollectorConfig(world="", action_space="", out="", yaw_weights=(0.25, 0.5, 0.25),
                             speed_weights=(1.0, 3.0))  # fmt: skip
    weights = action_weights(space, config)
    np.testing.assert_allclose(weights, [1 / 16, 1 / 8, 1 / 16, 3 / 16, 3 / 8, 3 / 16])
    assert np.isclose(weights.sum(), 1.0)
    with pytest.raises(ValueError, match="speed_weights has 1 entries for 2 speeds"):
        action_weights(
            space,
            CollectorConfig(
                world="", action_space="", out="", yaw_weights=(1, 1, 1), speed_weights=(1.0,)
            ),
        )


def test_collect_is_chunked_and_resumable(tmp_path):
    config = CollectorConfig(
        world=TINY,
        action_space=str(BRINGUP / "config" / "action_space.yaml"),
        out=str(tmp_path / "ds"),
        layouts=(0,),
        chunks_per_layout=2,
        examples_per_chunk=40,
        workers=1,
    )
    first = collect(config)
    assert first["collected"] == 80 and first["total"] == 80
    assert first["kept_touching_fraction"] == 0.0  # ground truth: no kept future touches
    assert sum(first["ends"].values()) == first["episodes"] > 0
    again = collect(config)  # nothing left to do
    assert again["collected"] == 0 and again["total"] == 80
    batches = list(dataset.batches(config.out, 16, seed=0))
    assert len(batches) == 5 and batches[0]["rgb"].shape == (16, 100, 100, 3)
    assert dataset.count_examples(config.out) == 80
    other = CollectorConfig(**{**config.__dict__, "examples_per_chunk": 50})
    with pytest.raises(ValueError, match="another configuration"):
        collect(other)
