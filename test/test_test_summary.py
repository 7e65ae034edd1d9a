"""tools/test_summary.py: counts per runner, and which launch tests it hands back for a retry."""

import importlib.util
from pathlib import Path

import pytest

TOOL = Path(__file__).resolve().parents[1] / "tools" / "test_summary.py"
spec = importlib.util.spec_from_file_location("test_summary", TOOL)
test_summary = importlib.util.module_from_spec(spec)
spec.loader.exec_module(test_summary)


def suite(*cases: str) -> str:
    return "<testsuite>" + "".join(cases) + "</testsuite>"


PASS = '<testcase classname="A" name="ok"/>'
FAIL = '<testcase classname="A" name="bad"><failure message="x"/></testcase>'
ERROR = '<testcase classname="B" name="err"><error message="y"/></testcase>'
SKIP = '<testcase classname="A" name="later"><skipped/></testcase>'


@pytest.fixture
def workspace(tmp_path):
    """A results folder and a source tree with one launch file, as catkin lays them out."""
    src = tmp_path / "src"
    (src / "hip_bringup" / "test" / "ros").mkdir(parents=True)
    (src / "hip_bringup" / "test" / "ros" / "stack.test").write_text(
        '<launch><test test-name="stack_node" pkg="hip_bringup" type="t.py"/></launch>'
    )
    results = tmp_path / "results"
    (results / "hip_planner").mkdir(parents=True)
    (results / "hip_bringup").mkdir(parents=True)
    return src, results


def write(results: Path, package: str, name: str, text: str) -> Path:
    path = results / package / name
    path.write_text(text)
    return path


def test_all_passing_counts_each_case_and_skips_skipped(workspace, capsys):
    _, results = workspace
    write(results, "hip_planner", "gtest-test_grid.xml", suite(PASS, PASS, SKIP))
    write(results, "hip_bringup", "rosunit-stack_node.xml", suite(PASS))
    assert test_summary.main(str(results)) == 0
    out = capsys.readouterr().out
    assert "gtest: 2 passed, 0 failed" in out
    assert "rostest: 1 passed, 0 failed" in out


def test_failures_errors_and_crashes_are_named(workspace, capsys):
    _, results = workspace
    write(results, "hip_planner", "gtest-test_grid.xml", suite(PASS, FAIL, ERROR))
    write(results, "hip_planner", "MISSING-gtest-test_stamp.xml", suite())
    write(results, "hip_bringup", "rosunit-stack_node.xml", suite(PASS))
    assert test_summary.main(str(results)) == 1
    out = capsys.readouterr().out
    assert "failed: hip_planner/gtest-test_grid.xml: A.bad" in out
    assert "failed: hip_planner/gtest-test_grid.xml: B.err" in out
    assert "hip_planner/MISSING-gtest-test_stamp.xml: no results" in out
    assert "gtest: 1 passed, 3 failed" in out


def test_a_runner_without_results_fails(workspace, capsys):
    _, results = workspace
    write(results, "hip_planner", "gtest-test_grid.xml", suite(PASS))
    assert test_summary.main(str(results)) == 1
    assert "no results for: rostest" in capsys.readouterr().out


def test_failed_launch_tests_are_removed_and_their_targets_returned(workspace):
    src, results = workspace
    gtest = write(results, "hip_planner", "gtest-test_grid.xml", suite(FAIL))
    node = write(results, "hip_bringup", "rosunit-stack_node.xml", suite(FAIL))
    launch = write(results, "hip_bringup", "rostest-test_ros_stack.xml", suite(PASS))
    targets = test_summary.retry_launch_tests(str(results), str(src))
    assert targets == ["run_tests_hip_bringup_rostest_test_ros_stack.test"]
    assert not node.exists()  # rerun writes it again
    assert launch.exists() and gtest.exists()  # passed, or not a launch test


def test_a_crashed_launch_file_is_retried_too(workspace):
    src, results = workspace
    write(results, "hip_bringup", "MISSING-rostest-test_ros_stack.xml", suite())
    assert test_summary.retry_launch_tests(str(results), str(src)) == [
        "run_tests_hip_bringup_rostest_test_ros_stack.test"
    ]
    assert test_summary.failed_files(str(results)) == []
