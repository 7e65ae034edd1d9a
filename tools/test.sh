#!/usr/bin/env bash
# Runs every HIP test: lint (clang-format, ruff), the C++ gtests and rostest
# integration tests (catkin_make run_tests), the robot-computer install
# (catkin_make install) and the Python tests (pytest). Sets up first.
# Prints each runner's summary; exits non-zero if any of them failed.
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV=${HIP_VENV:-$ROOT/.venv}
cd "$ROOT"

"$ROOT/tools/setup.sh" || { echo "[test] setup failed" >&2; exit 1; }

failed=()
section() { printf '\n======== %s ========\n' "$*"; }

section "lint"
"$ROOT/tools/lint.sh" || failed+=(lint)

section "gtest + rostest (catkin_make run_tests)"
(
  cd catkin_ws && export PATH=/usr/bin:$PATH &&
    rm -rf build/test_results &&
    catkin_make -j"$(nproc)" tests >>build.log 2>&1 &&
    catkin_make -j1 run_tests 2>&1 | tee run_tests.log | grep -E "^\[ *(RUN|OK|FAILED|PASSED) *\]|^\[ROSTEST\]|^\[Testcase:|SUMMARY|\* RESULT|^ \* (TESTS|ERRORS|FAILURES)"
) || true
"$VENV/bin/python" "$ROOT/tools/test_summary.py" catkin_ws/build/test_results || failed+=(gtest/rostest)

section "install space (catkin_make install)"
"$ROOT/tools/build.sh" install || failed+=(install)

section "pytest"
(
  set +u
  # shellcheck disable=SC1091
  source catkin_ws/devel/setup.bash
  "$VENV/bin/python" -m pytest
) || failed+=(pytest)

section "summary"
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED: ${failed[*]}"
  exit 1
fi
echo "all test runners passed"
