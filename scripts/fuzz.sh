#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Build the libFuzzer tree (build-fuzz/, clang with ASan + UBSan) and run every fuzz target for
# SECONDS each (default 30) through the `fuzz`-labelled ctest tests, at most JOBS at once
# (FUZZ_JOBS, default 1). New inputs accumulate in build-fuzz/tests/fuzz/smoke-corpus/<target>;
# crashes land in build-fuzz/tests/fuzz/artifacts/<target>/ and make the script fail.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-30}
jobs=${FUZZ_JOBS:-1}
clang=${RADIANCE_FUZZ_CXX:-clang++-14}
cd "$repo"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER="$clang" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRADIANCE_FUZZ=ON -DRADIANCE_FUZZ_SMOKE_SECONDS="$seconds" \
  ${RADIANCE_PYTHON:+-DRADIANCE_PYTHON="$RADIANCE_PYTHON"} >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_targets
status=0
ctest --test-dir build-fuzz -L fuzz -j "$jobs" --output-on-failure || status=$?
for log in build-fuzz/tests/fuzz/logs/*.log; do
  [ -e "$log" ] || continue
  execs=$(grep -E '^stat::number_of_executed_units:' "$log" | awk '{print $2}')
  echo "$(basename "$log" .log): execs=${execs:-?} $(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1)"
done
exit $status
