#!/usr/bin/env python3
"""Summarises catkin's JUnit results per runner (gtest, rostest); exit 1 on any failure.

catkin writes one XML file per test executable into build/test_results/<package>/:
gtest-<name>.xml, rostest-<name>.xml, and MISSING-<name>.xml when an executable
crashed or wrote nothing.

`--retry-launch-tests SRC` instead removes the failed results of each launch (.test)
file under SRC that has one and prints that file's catkin target, one per line:
tools/test.sh runs those once more, since a launch test on a loaded machine can miss a
real-time deadline. Failed gtests are left as they are (they are deterministic).
"""

import re
import sys
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path


def runner_of(path: Path) -> str:
    name = path.name
    if name.startswith("MISSING-"):
        name = name[len("MISSING-") :]
    runner = name.split("-", 1)[0]
    # rosunit-*.xml hold the test cases of a rostest test node.
    return "rostest" if runner == "rosunit" else runner


def case_failed(case: ET.Element) -> bool:
    return case.find("failure") is not None or case.find("error") is not None


def test_cases(path: Path) -> list[ET.Element]:
    """The test cases of one result file; none for a MISSING- file (a crash)."""
    if path.name.startswith("MISSING-"):
        return []
    return list(ET.parse(path).getroot().iter("testcase"))


def failed_files(results_dir: str) -> list[Path]:
    """The result files holding a failure or error, or no test case at all."""
    return [
        path
        for path in sorted(Path(results_dir).glob("*/*.xml"))
        if not (cases := test_cases(path)) or any(map(case_failed, cases))
    ]


def retry_launch_tests(results_dir: str, src: str) -> list[str]:
    """Removes the failed results of launch files and returns their catkin targets
    (run_tests_<pkg>_rostest_<path>).

    rostest-<path with '/' as '_'>.xml names the launch file; rosunit-<test-name>.xml
    the test node, found by its test-name attribute."""
    launch_files = {}  # (package, mangled path or test-name) -> target
    for test in Path(src).glob("*/test/**/*.test"):
        package = test.relative_to(src).parts[0]
        rel = test.relative_to(Path(src) / package)
        target = f"run_tests_{package}_rostest_{str(rel).replace('/', '_')}"
        launch_files[(package, "rostest-" + str(rel.with_suffix("")).replace("/", "_"))] = target
        for name in re.findall(r'test-name="([^"]+)"', test.read_text()):
            launch_files[(package, "rosunit-" + name)] = target
    targets = []
    for path in failed_files(results_dir):
        stem = path.stem.removeprefix("MISSING-")
        target = launch_files.get((path.parent.name, stem)) or launch_files.get(
            (path.parent.name, "rostest-" + stem)
        )
        if target:
            path.unlink()
            if target not in targets:
                targets.append(target)
    return targets


def main(results_dir: str) -> int:
    files = sorted(Path(results_dir).glob("*/*.xml"))
    passed, failed = Counter(), Counter()
    failures = []
    for path in files:
        runner = runner_of(path)
        cases = test_cases(path)
        if not cases:
            failed[runner] += 1
            failures.append(f"{path.parent.name}/{path.name}: no results (crashed or not run)")
            continue
        for case in cases:
            if case_failed(case):
                failed[runner] += 1
                failures.append(
                    f"{path.parent.name}/{path.name}: {case.get('classname')}.{case.get('name')}"
                )
            elif case.find("skipped") is None:
                passed[runner] += 1
    for line in failures:
        print(f"  failed: {line}")
    runners = sorted(set(passed) | set(failed) | {"gtest", "rostest"})
    for runner in runners:
        print(f"{runner}: {passed[runner]} passed, {failed[runner]} failed")
    missing = [r for r in ("gtest", "rostest") if passed[r] + failed[r] == 0]
    if missing:
        print(f"no results for: {', '.join(missing)}")
    return 1 if failures or missing else 0


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["--retry-launch-tests"]:
        results = args[2] if len(args) > 2 else "catkin_ws/build/test_results"
        print("\n".join(retry_launch_tests(results, args[1])))
        sys.exit(0)
    sys.exit(main(args[0] if args else "catkin_ws/build/test_results"))
