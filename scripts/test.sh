#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test command: installs what is missing, builds with warnings fatal, runs the whole ctest
# suite, then builds again with AddressSanitizer + UndefinedBehaviorSanitizer and runs it there too,
# then a short libFuzzer smoke run of every fuzz target (clang, scripts/fuzz.sh).
#   scripts/test.sh           everything
#   scripts/test.sh --quick   the normal build and its tests only
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$repo/scripts/setup.sh"
cd "$repo"
jobs=$(nproc)
bash scripts/format.sh --check

build_and_test() {  # build_dir, extra cmake arguments...
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja -DRADIANCE_WERROR=ON -DRADIANCE_PYTHON="$RADIANCE_PYTHON" "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" -LE stress
}

build_and_test build -DCMAKE_BUILD_TYPE=RelWithDebInfo
if [ "${1:-}" != "--quick" ]; then
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    build_and_test build-sanitize -DCMAKE_BUILD_TYPE=Debug -DRADIANCE_SANITIZE=ON
  FUZZ_JOBS=$jobs bash "$repo/scripts/fuzz.sh" 15
fi
