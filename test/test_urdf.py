"""The Husky URDF (hip_bringup/urdf/husky.urdf) puts the sensors where the simulator does."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest

import husky_sim
from hip_eval.episode import bringup, world_file

URDF = bringup() / "urdf" / "husky.urdf"
WORLDS = sorted(p.stem for p in (bringup() / "worlds").glob("*.yaml"))


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    # URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (np.cos, np.sin))
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def joints() -> dict[str, tuple[str, np.ndarray]]:
    """child link -> (parent link, 4x4 parent_T_child) of every joint."""
    out = {}
    for joint in ET.parse(URDF).getroot().iter("joint"):
        origin = joint.find("origin")
        xyz = [
            float(v)
            for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()
        ]
        rpy = [
            float(v)
            for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()
        ]
        t = np.eye(4)
        t[:3, :3] = rpy_matrix(*rpy)
        t[:3, 3] = xyz
        out[joint.find("child").get("link")] = (joint.find("parent").get("link"), t)
    return out


def in_base(link: str) -> np.ndarray:
    tree, t = joints(), np.eye(4)
    while link != "base_link":
        parent, step = tree[link]
        t = step @ t
        link = parent
    return t


def test_every_link_hangs_from_base_link_and_every_joint_is_fixed():
    root = ET.parse(URDF).getroot()
    links = {link.get("name") for link in root.iter("link")}
    tree = joints()
    assert set(tree) | {"base_link"} == links
    for link in links:
        in_base(link)  # reaches base_link: no loop, no orphan
    assert {j.get("type") for j in root.iter("joint")} == {"fixed"}


@pytest.mark.parametrize("world", WORLDS)
def test_the_sensor_frames_are_the_simulators(world):
    sim = husky_sim.Simulator(str(world_file(world)), 0)
    base = sim.state().pose
    camera = np.linalg.inv(base) @ sim.camera_pose()
    lidar = np.linalg.inv(base) @ sim.lidar_pose()
    np.testing.assert_allclose(in_base("camera_optical"), camera, atol=1e-5)
    np.testing.assert_allclose(in_base("lidar"), lidar, atol=1e-5)
