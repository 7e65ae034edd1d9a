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
        types += [e["type"] for e in sim.step(1.0, 0.0)["events"]]
    assert types[:2] == ["contact", "stuck"]
    assert sim.state()["x"] == pytest.approx(3.0, abs=0.1)
    assert sim.time == pytest.approx(200 / 30)


def _trace(sim, seed):
    sim.reset(seed)
    out = []
    for k in range(120):
        sim.step(0.7, 0.4 * np.sin(k / 9))
        out.append((sim.state()["x"], sim.state()["y"], sim.state()["yaw"]))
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
    wall = [c["name"] for c in info["classes"]].index("wall")
    prims = info["primitives"]
    assert prims[primitive[42, 50]]["class_index"] == wall
    assert 5.5 < depth[42, 50] < 5.7
    points, owner, ring = sim.lidar()
    assert points.shape[1] == 3 and len(points) == len(owner) == len(ring) > 1000
    assert np.all(np.linalg.norm(points, axis=1) <= 25.0 + 1e-3)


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
