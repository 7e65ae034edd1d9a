#!/usr/bin/env bash
# The main job: HIP driving the simulated Husky to a goal with the shipped models
# (hip_bringup/scripts/demo.py: prints progress and the outcome, writes
# docs/images/demo.png). Extra arguments go to demo.py (--seed, --method, ...).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
missing=()
[ -f "$ROOT/models/dim_rgbd.pt" ] || missing+=("models/dim_rgbd.pt, the trained imitative model (issue #5)")
[ -f "$ROOT/models/trajectory_library.csv" ] || missing+=("models/trajectory_library.csv (issue #5)")
if [ ${#missing[@]} -gt 0 ]; then
  echo "[demo] the main job cannot run yet; missing:"
  printf '  - %s\n' "${missing[@]}"
  exit 1
fi
exec "$ROOT/tools/run.sh" /usr/bin/python3 "$ROOT/catkin_ws/src/hip_bringup/scripts/demo.py" \
  --out "$ROOT/docs/images/demo.png" "$@"
