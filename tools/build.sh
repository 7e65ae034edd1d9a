#!/usr/bin/env bash
# Builds the catkin workspace (Release, Debian's python3). Incremental: a
# second run with nothing changed only checks timestamps.
# Usage: tools/build.sh [extra catkin_make arguments, e.g. tests or install]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT/catkin_ws"
# catkin and every ROS Python tool need Debian's python3, not the one first on PATH.
export PATH=/usr/bin:$PATH
args=(-DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON
  "-DHIP_VENV=${HIP_VENV:-$ROOT/.venv}")
# catkin_make re-runs cmake whenever cmake arguments are given; give them only
# the first time (they stay in the cache) so that an unchanged tree rebuilds nothing.
[ -f build/CMakeCache.txt ] && args=()
printf '[build] catkin_make %s\n' "${args[*]} $*"
catkin_make -j"$(nproc)" "${args[@]}" "$@" >build.log 2>&1 || { tail -50 build.log; echo "[build] failed: full log in catkin_ws/build.log" >&2; exit 1; }
grep -E "warning:|error:" build.log | head -20 || true
echo "[build] ok"
