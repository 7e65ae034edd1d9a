#!/usr/bin/env bash
# The main job: HIP driving the simulated Husky to a goal with the shipped model.
# Its pieces arrive with issues #3 (husky_sim), #4 (hip_costmap), #5 (the learner
# and its models) and #6 (hip_planner, sim.launch); until they do, this says
# what is missing and fails.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
missing=()
[ -f "$ROOT/catkin_ws/src/hip_bringup/launch/sim.launch" ] || missing+=("hip_bringup/launch/sim.launch (issue #6)")
[ -f "$ROOT/models/dim_rgbd.pt" ] || missing+=("models/dim_rgbd.pt, the trained imitative model (issue #5)")
[ -f "$ROOT/models/trajectory_library.csv" ] || missing+=("models/trajectory_library.csv (issue #5)")
if [ ${#missing[@]} -gt 0 ]; then
  echo "[demo] the main job cannot run yet; missing:"
  printf '  - %s\n' "${missing[@]}"
  exit 1
fi
echo "[demo] sim.launch and models exist but the demo driver is not written yet (issue #6)" >&2
exit 1
