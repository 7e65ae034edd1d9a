#!/usr/bin/env bash
# The main job: HIP driving the simulated Husky to a goal with the shipped models
# (hip_bringup/scripts/demo.py: prints progress and the outcome, writes demo.png).
# Extra arguments go to demo.py (--seed, --method, ...). Pictures go to $DEMO_OUT,
# by default ~/.ros/hip (outside the repository: a run changes no tracked file);
# DEMO_OUT=docs/images remakes the README's pictures.
set -euo pipefail
HYBRID_SCENE=${HYBRID_SCENE:-"out_of_distribution 52 23"}  # world, layout, seed
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
OUT=${DEMO_OUT:-"$HOME/.ros/hip"}
mkdir -p "$OUT"
missing=()
[ -f "$ROOT/models/dim_rgbd.pt" ] || missing+=("models/dim_rgbd.pt, the trained imitative model")
[ -f "$ROOT/models/trajectory_library.csv" ] || missing+=("models/trajectory_library.csv")
if [ ${#missing[@]} -gt 0 ]; then
  echo "[demo] the main job cannot run yet; missing:"
  printf '  - %s\n' "${missing[@]}"
  exit 1
fi
code=0
"$ROOT/tools/run.sh" /usr/bin/python3 "$ROOT/catkin_ws/src/hip_bringup/scripts/demo.py" \
  --out "$OUT/demo.png" "$@" || code=$?
# Then one seeded scene where the terms disagree (a development layout of the
# out-of-distribution world: a rock, then a painted wall, and tall grass and bushes
# along it between start and goal): HIP, the Learner and Costmap-only from the same
# start, in process, drawn in one picture.
echo "[demo] HIP, Learner and Costmap-only in one scene (in process):"
"$ROOT/tools/run.sh" python -m hip_eval.figures --compare $HYBRID_SCENE \
  --methods hip learner costmap --out "$OUT" || code=$?
echo "[demo] pictures in $OUT"
exit $code
