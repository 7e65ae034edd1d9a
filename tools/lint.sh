#!/usr/bin/env bash
# clang-format (C++) and ruff (Python) checks; `tools/lint.sh --fix` rewrites in place.
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV=${HIP_VENV:-$ROOT/.venv}
cd "$ROOT"
status=0
mapfile -t cpp < <(git ls-files -co --exclude-standard '*.cpp' '*.hpp' '*.h' '*.cc')
if [ "${1:-}" = "--fix" ]; then
  [ ${#cpp[@]} -eq 0 ] || clang-format -i "${cpp[@]}"
  "$VENV/bin/ruff" format . && "$VENV/bin/ruff" check --fix .
  exit
fi
if [ ${#cpp[@]} -gt 0 ]; then
  if clang-format --dry-run --Werror "${cpp[@]}"; then
    echo "clang-format: ${#cpp[@]} files formatted"
  else
    echo "clang-format: files above need 'tools/lint.sh --fix'"; status=1
  fi
fi
"$VENV/bin/ruff" check . || status=1
"$VENV/bin/ruff" format --check . || status=1
exit $status
