"""The robot-computer build: `catkin_make install` gives a self-contained install space.

tools/test.sh runs `tools/build.sh install` before pytest; these tests check what
a user of that install space (no source tree on PATH) relies on.
"""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
INSTALL = ROOT / "catkin_ws" / "install"


def in_install_space(command: str, install: Path = INSTALL) -> str:
    """Runs a bash command with only the install space sourced, from a neutral cwd."""
    env = {
        k: v for k, v in os.environ.items() if not k.startswith(("ROS_", "CMAKE_PREFIX", "HIP_"))
    }
    env["PYTHONPATH"] = ""
    env["PATH"] = "/usr/bin:/bin"
    result = subprocess.run(
        ["bash", "-c", f"source {install}/setup.bash && {command}"],
        cwd="/",
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    return result.stdout.strip()


@pytest.fixture(scope="module", autouse=True)
def install_space():
    if not (INSTALL / "setup.bash").exists():
        pytest.fail(f"{INSTALL} has no setup.bash: run 'tools/build.sh install' first")


def test_packages_resolve_to_install_space():
    packages = ("hip_msgs", "hip_grid", "husky_sim", "hip_costmap", "hip_planner", "hip_learner_py")
    for package in packages:
        assert in_install_space(f"rospack find {package}") == str(INSTALL / "share" / package)


def test_tf2_tools_are_there_for_debugging_tf():
    for tool in ("view_frames.py", "echo.py"):  # rosrun tf2_tools <tool>
        assert in_install_space(f"rosrun --prefix echo tf2_tools {tool}").endswith(tool)


def test_core_libraries_and_headers_installed():
    for package, header in [
        ("husky_sim", "collision_heuristics.hpp"),
        ("hip_costmap", "inflation.hpp"),
        ("hip_planner", "directive_cost.hpp"),
    ]:
        assert (INSTALL / "include" / package / header).is_file()
        assert list((INSTALL / "lib").glob(f"lib{package}_core.*")), package
    assert (INSTALL / "include" / "hip_grid" / "grid.hpp").is_file()  # header-only: no library


def test_python_node_runs_with_debian_python_and_the_venv():
    node = INSTALL / "lib" / "hip_learner_py" / "scoring_service_node"
    assert node.is_file() and os.access(node, os.X_OK)
    # Shebang "env python3": with /usr/bin first on PATH that is Debian's python3.
    assert node.read_text().splitlines()[0] in ("#!/usr/bin/env python3", "#!/usr/bin/python3")
    # The env hook puts the venv's torch beside rospy and the installed messages.
    out = in_install_space(
        "/usr/bin/python3 -c 'import rospy, torch, hip_msgs.srv, hip_learner.scoring as s;"
        " print(s.__file__)'"
    )
    assert out.startswith(str(INSTALL))


def test_the_models_are_installed_and_the_env_hook_points_at_them():
    installed = INSTALL / "share" / "hip_learner_py" / "models"
    assert in_install_space("echo $HIP_MODELS_DIR") == str(installed)
    for name in ("dim_rgbd.pt", "bc_rgbd.pt", "trajectory_library.csv", "dim_rgbd.md"):
        assert (installed / name).read_bytes() == (ROOT / "models" / name).read_bytes(), name


def test_a_copied_install_space_uses_its_own_files(tmp_path):
    # What a robot computer gets: install/ alone, somewhere else.
    copy = tmp_path / "hip_install"
    subprocess.run(["cp", "-a", str(INSTALL), str(copy)], check=True)
    assert in_install_space("echo $HIP_MODELS_DIR", copy) == str(
        copy / "share" / "hip_learner_py" / "models"
    )
    assert in_install_space("rospack find hip_planner", copy) == str(copy / "share" / "hip_planner")
    found = in_install_space(
        "/usr/bin/python3 -c 'import hip_learner.scoring as s; print(s.__file__)'", copy
    )
    assert found.startswith(str(copy))
    # No launch file, parameter file or Python module names the source tree.
    for path in copy.rglob("*"):
        if path.is_file() and path.suffix in (".launch", ".yaml", ".py", ".rviz"):
            assert str(ROOT) not in path.read_text(errors="ignore"), path
