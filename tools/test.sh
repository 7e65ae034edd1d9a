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
  "$VENV/bin/python" "$ROOT/tools/test_summary.py" catkin_ws/build/test_results || failed+=(catkin)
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
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED: ${failed[*]}"
  exit 1
fi
echo "all test runners passed"
