"""Helpers shared by the benchmarks: medians within one run (never asserted) and the commit
a result was measured at."""

import json
import statistics
import subprocess
import time
from pathlib import Path


def median_ms(fn, repeats: int) -> float:
    """Median wall time of `fn()` in milliseconds over `repeats` calls, after one warm-up."""
    fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times)


def measured_at() -> str:
    """The commit the working tree stands at, `+changes` when its code (the workspace,
    the benches, the models, the tools) differs from it: what a result file says it was
    measured at."""
    root = Path(__file__).resolve().parents[1]

    def git(*args: str) -> str:
        return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True).stdout

    head = git("rev-parse", "--short", "HEAD").strip() or "unknown"
    # The code only: results being written and docs being edited change no measurement.
    changed = git("status", "--porcelain", "--untracked-files=no", "--", "catkin_ws", "bench",
                  "models", "tools", "Makefile", ":!bench/results", ":!*.md")  # fmt: skip
    return head + ("+changes" if changed else "")


def report(result: dict, summary: str | None) -> None:
    """Prints a study's result as JSON, and writes it to `summary` (its --summary) if given."""
    print(json.dumps(result, indent=1))
    if summary:
        Path(summary).write_text(json.dumps(result, indent=1) + "\n")


# What the workspace's setup.bash adds to an environment: a tree's tools/run.sh adds its
# own, and a process without them cannot import the workspace's packages.
WORKSPACE_VARS = ("PYTHONPATH", "ROS_PACKAGE_PATH", "CMAKE_PREFIX_PATH", "LD_LIBRARY_PATH",
                  "PKG_CONFIG_PATH", "HIP_MODELS_DIR", "ROSLISP_PACKAGE_DIRECTORIES")  # fmt: skip


def without_workspace(env: dict[str, str]) -> dict[str, str]:
    return {k: v for k, v in env.items() if k not in WORKSPACE_VARS}
