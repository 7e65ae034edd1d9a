"""The husky_sim Python module over the C++ core, and the pictures tool."""

from pathlib import Path

import numpy as np
import pytest

import husky_sim
from husky_sim import pictures

WORLDS = Path(__file__).resolve().parents[2] / "hip_bringup" / "worlds"
TINY = str(WORLDS / "tiny.yaml")


def test_step_drives_and_reports_events():
    sim = husky_sim.Simulator(TINY)
    sim.reset_at(1.5, 0.0, 0.0)  # the bush at (4, 0) is 2 m ahead
    types = []
    for _ in range(200):
        types += [e.type for e in sim.step(1.0, 0.0).events]
    assert types[:2] == ["contact", "stuck"]
    assert sim.state().x == pytest.approx(3.0, abs=0.1)
    assert sim.time == pytest.approx(200 * sim.frame_dt)


def test_results_are_read_only_structs_of_plain_values():
    sim = husky_sim.Simulator(TINY)
    sim.reset_at(1.5, 0.0, 0.0)  # the bush at (4, 0) is 2 m ahead
    contact = None
    while contact is None:
        contact = next((e for e in sim.step(1.0, 0.0).events if e.type == "contact"), None)
    assert contact.label == "rigid obstacle" and contact.value == 0.0
    assert isinstance(contact.time, float) and contact.x == pytest.approx(3.0, abs=0.1)
    state, odom, imu = sim.state(), sim.odometry(), sim.imu()
    assert isinstance(state.x, float) and isinstance(state.on_ground, bool)
    assert state.pose.shape == (4, 4) and state.pose.dtype == np.float64
    np.testing.assert_allclose(state.pose, sim.map_to_odom() @ sim.odom_to_base(), atol=1e-9)
    assert (state.x, state.y, state.z) == tuple(state.pose[:3, 3])
    assert odom.x == pytest.approx(1.5, abs=0.1)  # from the start, x ahead
    assert np.linalg.norm(imu.orientation_xyzw) == pytest.approx(1.0)
    assert imu.linear_acceleration.shape == (3,)
    for obj, field in [(state, "x"), (state, "pose"), (odom, "yaw"), (contact, "type")]:
        with pytest.raises(AttributeError):
            setattr(obj, field, 0.0)
    # The configuration read back is the one the sensors run with.
    config, k = sim.sensor_config(), sim.camera_intrinsics()
    assert (k.width, k.height) == (config.camera.width, config.camera.height)
    assert sim.camera()[0].shape == (config.camera.height, config.camera.width, 3)
    as_dict = config.to_dict()
    assert as_dict["lidar"]["vfov_deg"] == config.lidar.vfov_deg
    elevation = np.degrees(np.arcsin(sim.lidar()[0][:, 2] / np.linalg.norm(sim.lidar()[0], axis=1)))
    assert (
        config.lidar.vfov_deg[0] - 1
        <= elevation.min()
        < elevation.max()
        <= config.lidar.vfov_deg[1] + 1
    )
    np.testing.assert_array_equal(as_dict["camera"]["mount"], config.camera.mount)
    assert as_dict["frame_rate_hz"] == config.frame_rate_hz == pytest.approx(1 / sim.frame_dt)
    info = sim.world_info()
    assert info.primitives is info.primitives  # built once: indexing it in a loop is cheap
    assert info.heights.dtype == np.float32 and len(info.geofence) == 4


def _trace(sim, seed):
    sim.reset(seed)
    out = []
    for k in range(120):
        sim.step(0.7, 0.4 * np.sin(k / 9))
        out.append((sim.state().x, sim.state().y, sim.state().yaw))
    return out


def test_same_seed_same_episode():
    sim = husky_sim.Simulator(str(WORLDS / "in_distribution.yaml"), 2)
    first = _trace(sim, 5)
    assert first == _trace(sim, 5)  # exact equality, float for float
    assert first != _trace(sim, 6)


def test_sensor_arrays():
    sim = husky_sim.Simulator(TINY)
    sim.reset_at(0.0, 0.0, np.pi / 2)  # facing the wall at y = 6
    rgb, depth, primitive = sim.camera()
    assert rgb.shape == (100, 100, 3) and rgb.dtype == np.uint8
    assert depth.shape == (100, 100) and depth.dtype == np.float32
    assert np.isinf(depth[0, 50])  # sky
    info = sim.world_info()
    wall = [c.name for c in info.classes].index("wall")
    prims = info.primitives
    assert prims[primitive[42, 50]].class_index == wall
    assert 5.5 < depth[42, 50] < 5.7
    points, owner, ring = sim.lidar()
    assert points.shape[1] == 3 and len(points) == len(owner) == len(ring) > 1000
    assert np.all(np.linalg.norm(points, axis=1) <= 25.0 + 1e-3)


@pytest.mark.parametrize("sensor", ["camera", "lidar"])
def test_a_sensor_renders_a_past_pose_as_it_was_then(sensor):
    # Exactly: episodes render camera frames and insert LiDAR scans late.
    sim = husky_sim.Simulator(TINY)
    sim.reset_at(0.0, 0.0, np.pi / 2)
    take = getattr(sim, sensor)
    then, before = sim.state().pose, take()
    for _ in range(30):
        sim.step(1.0, 0.5)
    assert not np.array_equal(take()[1], before[1])  # it has moved
    for now, was in zip(take(then), before, strict=True):
        np.testing.assert_array_equal(now, was)


def test_obstacle_map_marks_rigid_objects_only():
    sim = husky_sim.Simulator(TINY)
    grid, origin, resolution = sim.obstacle_map(0.1)

    def cell(x, y):
        return grid[int((y - origin[1]) / resolution), int((x - origin[0]) / resolution)]

    assert cell(4.0, 0.0) == 1  # bush
    assert cell(5.02, 3.02) == 1  # trunk
    assert cell(-3.6, 0.2) == 0  # grass
    assert cell(-6.0, -6.0) == 0


def test_malformed_world_names_the_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        (WORLDS / "tiny.yaml").read_text().replace("resolution: 0.25", "resolutoin: 0.25")
    )
    with pytest.raises(
        husky_sim.WorldFileError, match=r"bad.yaml: terrain.resolutoin: unknown key"
    ):
        husky_sim.Simulator(str(bad))


def test_pictures_are_written(tmp_path):
    pictures.main([TINY, "--x", "-6", "--y", "0", "--yaw", "0", "--out", str(tmp_path)])
    from PIL import Image

    for name, min_size in [("tiny_top.png", 600), ("tiny_rgb.png", 400), ("tiny_depth.png", 300)]:
        with Image.open(tmp_path / name) as image:
            assert min(image.size) >= min_size, name
