#!/usr/bin/env bash
# make test-asan: the C++ gtests built with AddressSanitizer and UndefinedBehaviorSanitizer
# in their own build space (catkin_ws/build_asan, devel_asan), then run; any report
# fails the run. The Release build is untouched. Sets up first (packages, main build).
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$ROOT/tools/setup.sh" >/dev/null || { echo "[asan] setup failed" >&2; exit 1; }
cd "$ROOT/catkin_ws"
export PATH=/usr/bin:$PATH
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
args=()
[ -f build_asan/CMakeCache.txt ] || args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON
  "-DHIP_VENV=${HIP_VENV:-$ROOT/.venv}" "-DCMAKE_CXX_FLAGS=$flags"
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
  "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined")
echo "[asan] building the gtests (catkin_ws/build_asan.log)"
catkin_make --build build_asan -DCATKIN_DEVEL_PREFIX="$PWD/devel_asan" "${args[@]}" \
  -j"$(nproc)" tests >build_asan.log 2>&1 || { tail -30 build_asan.log; echo "[asan] build failed" >&2; exit 1; }
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for test in devel_asan/lib/*/test_*; do
  [ -x "$test" ] || continue
  if "$test" --gtest_brief=1 >"$test.log" 2>&1; then
    echo "[asan] ok     $test"
  else
    echo "[asan] FAILED $test (log: catkin_ws/$test.log)"
    tail -30 "$test.log"
    failed+=("$test")
  fi
done
[ ${#failed[@]} -eq 0 ] || { echo "[asan] ${#failed[@]} failed: ${failed[*]}"; exit 1; }
echo "[asan] all gtests passed under ASan+UBSan"
