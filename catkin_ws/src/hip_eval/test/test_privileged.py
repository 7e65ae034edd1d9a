"""hip_eval.privileged: the diagnostic learned term that knows every rigid part."""

from dataclasses import asdict

import numpy as np
import pytest

import husky_sim
from hip_eval import campaign, stats
from hip_eval.episode import EpisodeSpec, bringup, run_episode
from hip_eval.privileged import (
    COST_MARGIN,
    LETHAL_MARGIN,
    PENALTY,
    grass_free_costs,
    grass_free_raw,
    privileged_scores,
)
from hip_learner.frames import to_world_frame
from husky_sim.clearance import RADIUS, ClearanceMap, colliding


@pytest.fixture(scope="module")
def tiny():
    return husky_sim.Simulator(str(bringup() / "worlds" / "tiny.yaml"), 0)


def test_the_clearance_grid_agrees_with_the_simulators_clearance(tiny):
    clearance = ClearanceMap(tiny)
    rng = np.random.default_rng(0)
    points = rng.uniform(-9.5, 9.5, (300, 2))
    exact = np.array([tiny.rigid_clearance(x, y) for x, y in points])
    near = exact < 3.0  # rigid_clearance is capped
    grid = clearance.clearance(points)
    assert near.sum() > 20
    # To within a blocked cell's half-diagonal (3.5 cm) and the cell a point falls in.
    np.testing.assert_allclose(grid[near], exact[near], atol=0.04)


def test_trajectories_through_or_beside_a_bush_are_told_apart(tiny):
    clearance = ClearanceMap(tiny)
    ahead = np.stack([np.linspace(0.2, 2.0, 10), np.zeros(10)], -1)  # 2 m straight ahead
    beside = ahead + [0.0, 1.2]
    positions = np.stack([ahead, beside])
    # From (2, 0) facing +x the bush at (4, 0) (radius 0.5) is in the way of `ahead`; the
    # line 1.2 m to the left passes 0.7 m from its surface.
    hit = colliding(clearance, to_world_frame(positions, (2.0, 0.0, 0.0)))
    assert hit.tolist() == [True, False]
    # Turned to face -x, neither trajectory goes near it.
    assert colliding(clearance, to_world_frame(positions, (2.0, 0.0, np.pi))).tolist() == [
        False,
        False,
    ]
    scores = privileged_scores(np.array([-3.0, -5.0]), clearance, positions, (2.0, 0.0, 0.0))
    np.testing.assert_allclose(scores, [-3.0 - PENALTY, -5.0])
    assert 0.3 < RADIUS < 0.6


def test_privileged_is_a_setting_of_the_learned_methods_only():
    assert campaign.parse_condition("learner,privileged=1") == {
        "method": "learner",
        "privileged": True,
    }
    record = {**asdict(EpisodeSpec("w", 50, 0, "hip", privileged=True)), "success": True}
    assert stats.condition_name(record) == "hip,privileged=1"
    with pytest.raises(ValueError, match="privileged is a diagnostic of hip and learner"):
        run_episode(EpisodeSpec("tiny", 0, 0, "straight", privileged=True))


def test_records_written_before_a_spec_field_existed_still_resume():
    spec = EpisodeSpec("in_distribution_sparse", 100, 3, "straight")
    old = {k: v for k, v in asdict(spec).items() if k != "privileged"}
    assert campaign.key_of(old) == campaign.key_of(asdict(spec))


def test_the_privileged_grid_keeps_a_bushs_cells_and_clears_the_rest(tiny):
    clearance = ClearanceMap(tiny)
    # A 20 x 20 m grid at 0.1 m in an odom frame 1 m behind the map's (map = odom + (1, 0)):
    # lethal (254) over the bush at map (4, 0) and over the grass patch at map (-3.4, 0),
    # where no rigid part is; an unknown (255) cell there stays unknown.
    res, origin, shift = 0.1, (-10.0, -10.0), (1.0, 0.0, 0.0)
    raw = np.zeros((200, 200), np.uint8)

    def cell(x, y):  # the row, column of the map-frame point
        return int((y - shift[1] - origin[1]) / res), int((x - shift[0] - origin[0]) / res)

    bush, patch, unknown = cell(4.0, 0.0), cell(-3.4, 0.0), cell(-3.4, 0.4)
    raw[bush], raw[patch], raw[unknown] = 254, 254, 255
    out = grass_free_raw(raw, origin, res, clearance, shift)
    assert (out[bush], out[patch], out[unknown]) == (254, 0, 255)
    # The costmap term: nothing in the grass, the bush's cost kept.
    xy = np.array([[3.0, 0.0], [-4.4, 0.0]])  # odom frame: map (4, 0) and (-3.4, 0)
    costs = grass_free_costs(np.array([9.0, 9.0]), xy, clearance, shift)
    np.testing.assert_allclose(costs, [9.0, 0.0])
    assert LETHAL_MARGIN < COST_MARGIN


def test_privileged_grid_is_a_setting_of_the_geometric_methods_only():
    assert campaign.parse_condition("costmap,privileged_grid=1") == {
        "method": "costmap",
        "privileged_grid": True,
    }
    record = {**asdict(EpisodeSpec("w", 50, 0, "costmap", privileged_grid=True)), "success": True}
    assert stats.condition_name(record) == "costmap,privileged_grid=1"
    with pytest.raises(ValueError, match="privileged_grid is a diagnostic of hip and costmap"):
        run_episode(EpisodeSpec("tiny", 0, 0, "learner", privileged_grid=True))


def test_the_privileged_grid_keeps_steep_ground_too(tiny):
    # tiny's steep knoll in the south-east corner: what the costmap's slope layer marks.
    plain, kept = ClearanceMap(tiny), ClearanceMap(tiny, max_slope_deg=20.0)
    knoll = np.stack(np.meshgrid(np.linspace(5, 9, 9), np.linspace(-9, -5, 9)), -1).reshape(-1, 2)
    assert (kept.clearance(knoll) < plain.clearance(knoll) - 0.5).any()
    assert (kept.clearance(knoll) <= plain.clearance(knoll) + 0.04).all()
