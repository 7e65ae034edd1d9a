"""The collector: robot-frame examples, and the sequence into a collision dropped."""

from pathlib import Path

import numpy as np
import pytest

import husky_sim
from hip_learner import dataset
from hip_learner.data import (
    H_PAST,
    ActionSpace,
    CollectorConfig,
    H,
    collect,
    episode_examples,
    run_episode,
    to_robot_frame,
)

BRINGUP = Path(__file__).resolve().parents[2] / "hip_bringup"
TINY = str(BRINGUP / "worlds" / "tiny.yaml")


def test_robot_frame():
    xy = np.array([[1.0, 1.0], [1.0, 2.0]])
    local = to_robot_frame(xy, (1.0, 1.0, np.pi / 2))  # facing +y
    np.testing.assert_allclose(local, [[0, 0], [1, 0]], atol=1e-12)


def test_action_space_file_is_strict(tmp_path):
    space = ActionSpace.load(BRINGUP / "config" / "action_space.yaml")
    assert space.actions().shape == (len(space.speeds) * len(space.yaw_rates), 2)
    bad = tmp_path / "a.yaml"
    bad.write_text("speeds: [1]\nyaw_rates: [0]\nhold_frames: [5, 9]\nspeed: 3\n")
    with pytest.raises(ValueError, match="unknown keys \\['speed'\\]"):
        ActionSpace.load(bad)


def test_the_drive_into_a_bush_is_dropped(tmp_path):
    # Straight ahead into tiny.yaml's bush at (4, 0) from (-6, 0): contact after ~9 s, stuck
    # 4 s later; the 8 s before the stuck event are removed.
    forward = tmp_path / "forward.yaml"
    forward.write_text("speeds: [1.0]\nyaw_rates: [0.0]\nhold_frames: [30, 30]\n")
    config = CollectorConfig(
        world=TINY, action_space=str(forward), out=str(tmp_path), yaw_weights=(1.0,)
    )
    sim = husky_sim.Simulator(TINY)
    samples, keep, end = run_episode(
        sim, np.random.default_rng(0), ActionSpace.load(forward), config, start=(-6.0, 0.0, 0.0)
    )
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
    again = collect(config)  # nothing left to do
    assert again["collected"] == 0 and again["total"] == 80
    batches = list(dataset.batches(config.out, 16, seed=0))
    assert len(batches) == 5 and batches[0]["rgb"].shape == (16, 100, 100, 3)
    assert dataset.count_examples(config.out) == 80
    other = CollectorConfig(**{**config.__dict__, "examples_per_chunk": 50})
    with pytest.raises(ValueError, match="another configuration"):
        collect(other)
