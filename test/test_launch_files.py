"""The launch files refuse bad arguments before starting anything."""

import subprocess
import xml.etree.ElementTree as ET

import pytest

from hip_costmap import NODE_KEYS as COSTMAP_NODE_KEYS
from hip_costmap import param_names
from hip_eval.episode import bringup
from hip_planner import DEFAULT_PHI, DEFAULT_PHI_UNFAMILIAR, METHODS, NAVIGATOR_KEYS, NODE_KEYS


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


@pytest.mark.parametrize("method", METHODS)
def test_every_method_parses(method):
    result = roslaunch_nodes("sim.launch", f"method:={method}")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "/hip_planner" in result.stdout


def test_the_launch_files_know_the_planners_methods():
    # planner.launch checks `method` against its own list (XML cannot ask the planner).
    launch = ET.parse(bringup() / "launch" / "planner.launch").getroot()
    known = next(a.get("value") for a in launch.iter("arg") if a.get("name") == "known_methods")
    assert known.split() == list(METHODS)
    expected = "unknown_method_expected_one_of_" + "_".join(METHODS)
    assert expected in ET.tostring(launch, encoding="unicode")


def roslaunch_params(*args: str) -> str:
    # --dump-params: every parameter the launch tree would set, as YAML.
    return subprocess.run(
        ["roslaunch", "--dump-params", "hip_bringup", *args],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    ).stdout


def test_the_paper_variants_restore_the_papers_form():
    import yaml

    shipped = yaml.safe_load(roslaunch_params("sim.launch"))
    paper = yaml.safe_load(
        roslaunch_params("sim.launch", "planner_variant:=paper", "costmap_variant:=paper")
    )
    assert shipped["/hip_planner/cost_to_go_lookahead"] > 0
    assert shipped["/hip_planner/footprint_length"] > 0
    assert shipped["/hip_costmap/grid_softmax"] == 0
    assert paper["/hip_planner/cost_to_go_lookahead"] == 0
    assert paper["/hip_planner/footprint_length"] == 0
    assert paper["/hip_planner/learned_cap"] == 0
    assert paper["/hip_planner/phi"] == DEFAULT_PHI
    assert paper["/hip_costmap/grid_softmax"] == 1
    assert paper["/hip_costmap/band_min"] == 1.0
    # An explicit phi still wins over the variant's.
    assert (
        yaml.safe_load(roslaunch_params("sim.launch", "planner_variant:=paper", "phi:=0.5"))[
            "/hip_planner/phi"
        ]
        == 0.5
    )


# Per node: the keys its table and the node's own struct read (navigator_params.hpp and
# node_params.hpp; costmap_params.hpp).
NODE_KEYS_READ = {
    "hip_planner": lambda: set(NAVIGATOR_KEYS) | set(NODE_KEYS),
    "hip_costmap": lambda: set(param_names()) | set(COSTMAP_NODE_KEYS),
}


@pytest.mark.parametrize("node", sorted(NODE_KEYS_READ))
def test_every_key_the_launch_tree_sets_is_read_by_the_node(node):
    # What the node's YAML, every variant of it and the launch files set under ~ is a
    # key the node reads: nothing is warned of and ignored.
    import yaml

    prefix = f"{node}_"
    variants = [""] + [
        f.stem[len(prefix) :] for f in (bringup() / "config").glob(prefix + "*.yaml")
    ]
    argument = {"hip_planner": "planner_variant", "hip_costmap": "costmap_variant"}[node]
    for variant in variants:
        params = yaml.safe_load(roslaunch_params("sim.launch", f"{argument}:={variant}"))
        keys = {k.split("/")[2] for k in params if k.startswith(f"/{node}/")}
        assert keys, variant
        assert keys <= NODE_KEYS_READ[node](), (variant, sorted(keys))


def test_an_episode_without_a_phi_runs_the_phi_the_node_would():
    # The node takes phi from hip_planner.yaml and its variant; so does an evaluation
    # spec that states none, and its record says which ran. The shipped ramp starts
    # below the paper's phi*, which the paper variant keeps.
    from dataclasses import asdict

    import yaml

    from hip_eval.campaign import key_of, spec_of
    from hip_eval.episode import EpisodeSpec, navigator_params, with_phi
    from hip_eval.stats import condition_name

    shipped = yaml.safe_load((bringup() / "config" / "hip_planner.yaml").read_text())
    spec = with_phi(EpisodeSpec("tiny", 0, 0, "hip"))
    assert spec.phi == shipped["phi"] != DEFAULT_PHI
    assert navigator_params(EpisodeSpec("tiny", 0, 0, "hip"))["phi"] == shipped["phi"]
    assert with_phi(EpisodeSpec("tiny", 0, 0, "hip", planner_variant="paper")).phi == DEFAULT_PHI
    assert with_phi(EpisodeSpec("tiny", 0, 0, "hip", phi=0.5)).phi == 0.5  # stated: kept
    # Where the ramp rises to is stated too; records from before, which state none, ran
    # DEFAULT_PHI_UNFAMILIAR or their variant's, and are named and matched as they ran.
    assert with_phi(EpisodeSpec("tiny", 0, 0, "hip")).phi_unfamiliar == shipped["phi_unfamiliar"]
    assert shipped["phi_unfamiliar"] != DEFAULT_PHI_UNFAMILIAR
    assert (
        with_phi(EpisodeSpec("tiny", 0, 0, "hip", planner_variant="ramp_v5")).phi_unfamiliar
        == DEFAULT_PHI_UNFAMILIAR
    )
    assert with_phi(EpisodeSpec("tiny", 0, 0, "hip", adaptive_phi=False)).phi_unfamiliar is None
    before = {**asdict(with_phi(EpisodeSpec("tiny", 0, 0, "hip"))), "phi_unfamiliar": None,
              "adaptive_phi_used": True}  # fmt: skip
    stated = with_phi(EpisodeSpec("tiny", 0, 0, "hip", phi_unfamiliar=DEFAULT_PHI_UNFAMILIAR))
    assert spec_of(before).phi_unfamiliar == DEFAULT_PHI_UNFAMILIAR
    assert key_of(before) == key_of(asdict(stated))
    assert condition_name(before) == condition_name({**asdict(stated), "adaptive_phi_used": True})
    assert "phi_unfamiliar" not in condition_name(before)
    # phi is HIP's alone: the other methods' specs keep the records' DEFAULT_PHI
    assert with_phi(EpisodeSpec("tiny", 0, 0, "costmap")).phi == DEFAULT_PHI
