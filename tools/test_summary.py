#!/usr/bin/env python3
"""Summarises catkin's JUnit results per runner (gtest, rostest); exit 1 on any failure.

catkin writes one XML file per test executable into build/test_results/<package>/:
gtest-<name>.xml, rostest-<name>.xml, and MISSING-<name>.xml when an executable
crashed or wrote nothing.
"""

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


def main(results_dir: str) -> int:
    files = sorted(Path(results_dir).glob("*/*.xml"))
    passed, failed = Counter(), Counter()
    failures = []
    for path in files:
        runner = runner_of(path)
        root = ET.parse(path).getroot()
        cases = list(root.iter("testcase"))
        if path.name.startswith("MISSING-") or not cases:
            failed[runner] += 1
            failures.append(f"{path.parent.name}/{path.name}: no results (crashed or not run)")
            continue
        for case in cases:
            if case.find("failure") is not None or case.find("error") is not None:
                failed[runner] += 1
                failures.append(f"{path.parent.name}: {case.get('classname')}.{case.get('name')}")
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
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "catkin_ws/build/test_results"))
