"""The launch files refuse bad arguments before starting anything."""

import subprocess

import pytest


def roslaunch_nodes(*args: str) -> subprocess.CompletedProcess:
    # --nodes parses the launch tree (every substitution) and lists its nodes.
    return subprocess.run(
        ["roslaunch", "--nodes", "hip_bringup", *args],
        capture_output=True,
        text=True,
        timeout=60,
    )


@pytest.mark.parametrize("launch", ["sim.launch", "robot.launch", "planner.launch"])
def test_an_unknown_method_fails_with_its_name(launch):
    result = roslaunch_nodes(launch, "method:=hybrid")
    assert result.returncode != 0
    assert "unknown_method_expected_one_of_hip_costmap_learner" in result.stdout + result.stderr


@pytest.mark.parametrize("method", ["hip", "costmap", "learner", "straight", "random", "bc"])
def test_every_method_parses(method):
    result = roslaunch_nodes("sim.launch", f"method:={method}")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "/hip_planner" in result.stdout
