#!/usr/bin/env bash
# Runs a command inside the HIP environment: the workspace's setup.bash (ROS
# paths, Debian's python3 first, the venv's packages) and the venv's python.
# Usage: tools/run.sh python -m husky_sim.pictures ...
set -eo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV=${HIP_VENV:-$ROOT/.venv}
# A sourced file sees this script's arguments, and catkin's setup.bash parses them: hide them.
args=("$@")
set --
# shellcheck disable=SC1091
source "$ROOT/catkin_ws/devel/setup.bash"
set -- "${args[@]}"
if [ "${1:-}" = python ]; then
  shift
  exec "$VENV/bin/python" "$@"
fi
exec "$@"
