"""The autumn world is the in-distribution world in other colours, and nothing else."""

import numpy as np
import pytest
import yaml

import husky_sim
from hip_eval.episode import world_file

SAME, OTHER = "in_distribution", "in_distribution_autumn"


def _without_colours(node):
    if isinstance(node, dict):
        return {k: _without_colours(v) for k, v in node.items() if k not in ("color", "name")}
    if isinstance(node, list):
        return [_without_colours(v) for v in node]
    return node


def _colours(node, out):
    if isinstance(node, dict):
        if "color" in node:
            out.append(tuple(node["color"]))
        for v in node.values():
            _colours(v, out)
    elif isinstance(node, list):
        for v in node:
            _colours(v, out)
    return out


def test_only_the_colours_differ_from_the_in_distribution_world():
    same, other = (yaml.safe_load(world_file(w).read_text()) for w in (SAME, OTHER))
    assert _without_colours(same) == _without_colours(other)
    assert [c for c in _colours(same, []) if c in _colours(other, [])] == []
    names = [c["name"] for c in same["classes"]]
    assert names == [c["name"] for c in other["classes"]]


@pytest.mark.parametrize("layout", [50, 57])
def test_a_layout_places_the_same_parts_and_the_lidar_sees_the_same(layout):
    sims = [husky_sim.Simulator(str(world_file(w)), layout) for w in (SAME, OTHER)]
    parts = [s.world_info().primitives for s in sims]
    assert len(parts[0]) == len(parts[1]) > 100
    for a, b in zip(*parts, strict=True):
        assert (a.shape, a.class_index, a.rigid) == (b.shape, b.class_index, b.rigid)
        assert np.array_equal(a.base, b.base) and a.radius == b.radius
    scans = [s.lidar() for s in sims]  # (points, ...) as the LiDAR returns them
    for a, b in zip(*scans, strict=True):
        assert np.array_equal(a, b)
    cameras = [s.camera() for s in sims]  # (rgb, depth, ...)
    assert np.array_equal(cameras[0][1], cameras[1][1], equal_nan=True)  # depth
    rgb = [c[0].astype(float) for c in cameras]
    assert np.abs(rgb[0] - rgb[1]).mean() > 10.0  # grey levels of 255
