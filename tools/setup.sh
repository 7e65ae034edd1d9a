#!/usr/bin/env bash
# Sets up everything HIP needs on a Debian 12 machine, idempotently:
#   1. the Debian packages in tools/debian-packages.txt (apt, as root or via sudo),
#   2. the Python venv (.venv, Debian's python3 with system site packages so that
#      rospy is visible) with requirements.txt,
#   3. git hooks from tools/hooks (commit subjects <= 72 characters), in a checkout,
#   4. the catkin workspace (catkin_make, Release).
# A second run checks each step and does nothing it need not do.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV=${HIP_VENV:-$ROOT/.venv}
SYS_PYTHON=/usr/bin/python3
log() { printf '[setup] %s\n' "$*"; }

# --- 1. Debian packages ---------------------------------------------------
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "[setup] not root and no sudo: cannot install Debian packages" >&2; exit 1; }
  SUDO=sudo
fi
mapfile -t packages < <(sed -e 's/#.*//' "$ROOT/tools/debian-packages.txt" | tr -s ' \t' '\n' | sed '/^$/d')
missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$pkg" 2>/dev/null || true)
  [ "${status:0:2}" = "ii" ] || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  log "Debian packages: all ${#packages[@]} present"
fi

# --- 2. Python venv -------------------------------------------------------
stamp="$VENV/.hip-requirements.sha256"
want=$(sha256sum "$ROOT/requirements.txt" | cut -d' ' -f1)
if [ -x "$VENV/bin/python" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
  log "venv $VENV: up to date"
else
  if [ ! -x "$VENV/bin/python" ]; then
    log "creating venv $VENV"
    "$SYS_PYTHON" -m venv --system-site-packages "$VENV"
  fi
  # The x86_64 torch pair pip takes is a CUDA build: the venv needs about 6.5 GB.
  # Say so before pip fills the disk and fails half-way with ENOSPC.
  need_kb=$((6500 * 1024))
  free_kb=$(df -Pk "$VENV" | awk 'NR == 2 { print $4 }')
  if [ "${free_kb:-0}" -lt "$need_kb" ]; then
    echo "[setup] not enough disk for the venv: $VENV needs about 6.5 GB, its filesystem has $((free_kb / 1024)) MB free" >&2
    exit 1
  fi
  log "installing requirements.txt into $VENV (torch takes about a minute)"
  # (pip warns about every local wheel mirror that lacks a package: noise, filtered)
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r "$ROOT/requirements.txt" 2>&1 \
    | { grep -v "is ignored: it is neither a file nor a directory" || true; }
  "$VENV/bin/python" -c "import rospy, torch, torchvision, sklearn" \
    || { echo "[setup] the venv cannot import rospy, torch, torchvision and sklearn together" >&2; exit 1; }
  echo "$want" >"$stamp"
fi

# --- 3. commit-message habit (subject <= 72 characters): only in a git checkout
if git -C "$ROOT" rev-parse --git-dir >/dev/null 2>&1 &&
  [ "$(git -C "$ROOT" config core.hooksPath || true)" != tools/hooks ]; then
  git -C "$ROOT" config core.hooksPath tools/hooks && log "git hooks: tools/hooks (commit-msg)"
fi

# --- 4. catkin workspace --------------------------------------------------
"$ROOT/tools/build.sh"
