#!/usr/bin/env bash
# Runs the HIP tests. Sets up first; prints each runner's summary; exits non-zero
# if any of them failed.
#   tools/test.sh [all]  everything (make test, CI): lint, the C++ gtests and rostest
#                        integration tests (catkin_make run_tests), the robot-computer
#                        install (catkin_make install) and every pytest test
#   tools/test.sh unit   no master, no Ray: gtests and pytest -m "not ros and not ray"
#   tools/test.sh ros    what starts ROS nodes: rostests and pytest -m ros
#   tools/test.sh ray    pytest -m ray (a local Ray instance)
# The pytest markers are declared in pyproject.toml.
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV=${HIP_VENV:-$ROOT/.venv}
MODE=${1:-all}
cd "$ROOT"
case "$MODE" in
  all | unit | ros | ray) ;;
  *) echo "[test] unknown mode '$MODE' (all, unit, ros, ray)" >&2; exit 2 ;;
esac

"$ROOT/tools/setup.sh" || { echo "[test] setup failed" >&2; exit 1; }

failed=()
details=$(mktemp)
retried=$(mktemp)
trap 'rm -f "$details" "$retried"' EXIT
section() { printf '\n======== %s ========\n' "$*"; }

# catkin targets that run the C++ and launch tests of this mode
case "$MODE" in
  all) targets=(run_tests) ;;
  unit) targets=(run_tests_hip_grid_gtest run_tests_hip_costmap_gtest run_tests_hip_planner_gtest
    run_tests_husky_sim_gtest) ;;
  ros) targets=(run_tests_hip_bringup_rostest run_tests_hip_learner_py_rostest) ;;
  ray) targets=() ;;
esac
case "$MODE" in
  all) markers="" ;;
  unit) markers="not ros and not ray" ;;
  *) markers=$MODE ;;
esac

if [ "$MODE" = all ]; then
  section "lint"
  "$ROOT/tools/lint.sh" || failed+=(lint)
fi

if [ ${#targets[@]} -gt 0 ]; then
  section "catkin_make ${targets[*]}"
  (
    cd catkin_ws && export PATH=/usr/bin:$PATH &&
      rm -rf build/test_results &&
      catkin_make -j"$(nproc)" tests >>build.log 2>&1 &&
      catkin_make -j1 "${targets[@]}" 2>&1 | tee run_tests.log | grep -E "^\[ *(RUN|OK|FAILED|PASSED) *\]|^\[ROSTEST\]|^\[Testcase:|SUMMARY|\* RESULT|^ \* (TESTS|ERRORS|FAILURES)"
  ) || true
  summary() { "$VENV/bin/python" "$ROOT/tools/test_summary.py" "$@"; }
  # A launch test can miss a real-time deadline on a loaded machine: each launch file
  # with a failure runs once more, and the retry is reported (a real failure fails twice).
  if ! summary catkin_ws/build/test_results >/dev/null; then
    summary catkin_ws/build/test_results | grep -E "^  failed:" | sed 's/^  failed:/  failed, retried:/' >>"$retried"
    for target in $(summary --retry-launch-tests catkin_ws/src catkin_ws/build/test_results); do
      echo "[test] retrying $target"
      (cd catkin_ws && PATH=/usr/bin:$PATH catkin_make -j1 "$target" >>run_tests.log 2>&1) || true
    done
  fi
  # Kept for the final summary: CI logs often show only their tail.
  summary catkin_ws/build/test_results | tee "$details" || failed+=(catkin)
fi

if [ "$MODE" = all ]; then
  section "install space (catkin_make install)"
  "$ROOT/tools/build.sh" install || failed+=(install)
fi

section "pytest${markers:+ -m \"$markers\"}"
(
  set +u
  # shellcheck disable=SC1091
  source catkin_ws/devel/setup.bash
  if [ -n "$markers" ]; then
    "$VENV/bin/python" -m pytest -m "$markers"
  else
    "$VENV/bin/python" -m pytest
  fi
) || failed+=(pytest)

section "summary"
cat "$retried"
if [ ${#failed[@]} -gt 0 ]; then
  grep -E "^  failed:" "$details"
  echo "FAILED: ${failed[*]}"
  exit 1
fi
echo "all test runners passed"
