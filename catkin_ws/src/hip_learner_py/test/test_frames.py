"""The Python side's one frame conversion, both directions, against the simulator's
own transforms."""

from pathlib import Path

import numpy as np

import husky_sim
from hip_learner.frames import compose, pose_of, to_robot_frame, to_world_frame

TINY = str(Path(__file__).resolve().parents[2] / "hip_bringup" / "worlds" / "tiny.yaml")


def test_robot_frame_has_x_ahead_and_y_left():
    xy = np.array([[1.0, 1.0], [1.0, 2.0], [0.0, 1.0]])
    local = to_robot_frame(xy, (1.0, 1.0, np.pi / 2))  # at (1, 1) facing +y
    np.testing.assert_allclose(local, [[0, 0], [1, 0], [0, 1]], atol=1e-12)


def test_world_frame_inverts_robot_frame_for_any_leading_shape():
    rng = np.random.default_rng(0)
    pose = (2.0, -3.0, 2.5)
    xy = rng.normal(size=(4, 5, 2))  # e.g. a library of 4 trajectories of 5 positions
    back = to_world_frame(to_robot_frame(xy, pose), pose)
    assert back.shape == xy.shape
    np.testing.assert_allclose(back, xy, atol=1e-12)
    assert to_world_frame(np.array([1.0, 0.0]), pose).shape == (2,)


def test_compose_and_pose_of_agree_with_the_simulators_transforms():
    sim = husky_sim.Simulator(TINY, 0)
    sim.reset(3)
    for _ in range(60):  # drive a curve, so odom and map differ by more than a shift
        sim.step(0.8, 0.5)
    odom = sim.odometry()
    state = sim.state()
    map_odom = pose_of(sim.map_to_odom())
    x, y, yaw = compose(map_odom, (odom.x, odom.y, odom.yaw))
    assert np.allclose((x, y), (state.x, state.y), atol=1e-6)
    assert abs(np.angle(np.exp(1j * (yaw - state.yaw)))) < 1e-6
    # A planar 3x3 transform reads the same way.
    c, s = np.cos(0.3), np.sin(0.3)
    assert np.allclose(pose_of(np.array([[c, -s, 4.0], [s, c, 5.0], [0, 0, 1]])), (4, 5, 0.3))
