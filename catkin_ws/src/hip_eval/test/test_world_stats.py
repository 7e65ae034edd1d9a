"""hip_eval.world_stats: which obstacles a straight start -> goal line crosses."""

import hashlib
import json

import numpy as np
import pytest

import husky_sim
from hip_eval import world_stats
from hip_eval.episode import bringup


@pytest.fixture(scope="module")
def tiny():
    """tiny.yaml: a bush at (4, 0), a tree at (5, 3), a novel wall along y = 6 from x = -2
    to 2, tall grass around (-3.4, 0)."""
    return husky_sim.Simulator(str(bringup() / "worlds" / "tiny.yaml"), 0).world_info()


@pytest.mark.parametrize(
    "start, goal, crossed",
    [
        ((0.0, 0.0), (8.0, 0.0), {"rigid", "any_rigid"}),  # through the bush
        ((-6.0, 0.0), (-1.0, 0.0), {"grass"}),  # through the grass
        ((-3.0, 5.0), (3.0, 7.0), {"novel", "any_rigid"}),  # through the wall
        ((-3.0, 6.5), (3.0, 6.5), set()),  # 0.4 m beside the wall: clear
        ((5.0, 1.5), (5.0, 8.0), {"any_rigid"}),  # the tree: rigid, but no grass look-alike
        ((0.0, -1.0), (8.0, -1.0), set()),  # 1 m beside the bush: clear
        ((0.0, -0.8), (8.0, -0.8), {"rigid", "any_rigid"}),  # 0.3 m: the Husky's side hits it
    ],
)
def test_a_line_crosses_what_its_swept_width_touches(tiny, start, goal, crossed):
    result = world_stats.crossings(tiny, start, goal)
    assert {group for group, hit in result.items() if hit} == crossed


def test_footprints_match_the_simulators():
    # The simulator's rigid clearance is the distance to the nearest rigid footprint
    # (0 inside, at most 10 m): tiny.yaml's bush, tree and wall, round ones and a box.
    sim = husky_sim.Simulator(str(bringup() / "worlds" / "tiny.yaml"), 0)
    info = sim.world_info()
    rigid = [p for p in info.primitives if p.rigid]
    assert {p.shape for p in rigid} >= {"box", "cylinder"}
    xs, ys = np.meshgrid(np.linspace(-8, 10, 37), np.linspace(-4, 9, 27))
    points = np.stack([xs.ravel(), ys.ravel()], axis=1)
    ours = np.clip(world_stats.footprint_distance(points, rigid).min(axis=0), 0.0, 10.0)
    theirs = np.array([sim.rigid_clearance(x, y) for x, y in points])
    np.testing.assert_allclose(ours, theirs, atol=1e-9)
    assert (theirs == 0).any() and (theirs > 0).any()  # inside some and clear of them


def test_the_statistics_cover_the_requested_pairs_and_name_the_world_file(tmp_path):
    out = tmp_path / "stats.json"
    world_stats.main(["--worlds", "tiny", "--episodes", "4", "--first-layout", "50",
                      "--per-layout", "2", "--out", str(out)])  # fmt: skip
    stats = json.loads(out.read_text())["tiny"]
    assert stats["episodes"] == 4 and stats["layouts"] == [50, 51]
    assert len(stats["world_file_sha256"]) == 64
    for key in ("grass", "rigid", "novel", "any_rigid"):
        assert 0.0 <= stats[f"{key}_crossing_fraction"] <= 1.0
    # tiny's fixed objects: one wall, one bush, one tree, 16 grass tufts in 400 m^2.
    assert stats["objects_per_100m2"]["grass"] == pytest.approx(4.0)
    assert stats["objects_per_100m2"]["novel"] == pytest.approx(0.25)


# The benchmark's world files are frozen after calibration (docs/SIMULATOR.md): a change
# is a new benchmark, to be calibrated again under a new name, not an edit of these.
FROZEN = {
    "in_distribution": "286b3700818439abfeae5ae38e00edfe54a849e7a232f916b129325581b29fe6",
    "out_of_distribution": "45449eea3d18a8c1e12c05691bd4d0880ad16c7d7aaa70752b6b204778dea873",
}
# The sparse worlds are the first campaign's files (docs/results/campaign_sparse.jsonl
# ran on them as in_distribution / out_of_distribution): sha256 of everything from
# `terrain:` on, i.e. all but their name and header comment.
SPARSE_BODIES = {
    "in_distribution_sparse": "1626d45ab828c87bdc8d98143568a8e4e81fea9bfb5ab9e1932de38274bdd3d8",
    "out_of_distribution_sparse": (
        "cc8d8330a5e609da2517a86dc917e2250fbf10b362cbc8fa7290bc4edbf9ab59"
    ),
}


@pytest.mark.parametrize("world", sorted(FROZEN))
def test_the_benchmark_world_files_are_the_calibrated_ones(world):
    assert world_stats.world_sha256(world) == FROZEN[world], (
        f"{world}.yaml changed after calibration: the benchmark's worlds are frozen"
    )


@pytest.mark.parametrize("world", sorted(SPARSE_BODIES))
def test_the_sparse_worlds_are_the_first_campaigns_worlds_renamed(world):
    text = (bringup() / "worlds" / f"{world}.yaml").read_text()
    assert f"\nname: {world}\n" in text
    body = text[text.index("\nterrain:") :].encode()
    assert hashlib.sha256(body).hexdigest() == SPARSE_BODIES[world]
