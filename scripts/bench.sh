#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The benchmark (speed, memory and error against OpenImageIO's builtin hdr, Radiance's pvalue and
# OpenEXR): builds Release in build-bench/, makes the inputs there, runs every peer and writes the
# report.
#   scripts/bench.sh           full run; the report goes to tests/bench/report/ (commit it only
#                              from a quiet machine)
#   scripts/bench.sh --quick   tiny inputs, short runs, report in build-bench/bench-quick/report
# Extra arguments go to tests/bench/bench.py (--repetitions N, --min-time S, --only a,b) and, for
# those it does not know, to radiance-bench (--benchmark_filter=REGEX and Google Benchmark's other
# flags). RADIANCE_SHARED_DIR names the shared/ folder when it is not ../shared.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$repo/scripts/setup.sh"
cd "$repo"
command_line="scripts/bench.sh${*:+ $*}"

build=build-bench
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DRADIANCE_PYTHON="$RADIANCE_PYTHON" >/dev/null
cmake --build "$build" -j "$(nproc)" --target radiance-bench radiance_imageio

if [ "${1:-}" = "--quick" ]; then
  work="$build/bench-quick" report="$build/bench-quick/report"
else
  work="$build/bench" report="tests/bench/report"
fi
exec "$RADIANCE_PYTHON" tests/bench/bench.py "$@" \
  --bench "$build/tests/bench/radiance-bench" --plugin-dir "$build/plugin" \
  --shared "${RADIANCE_SHARED_DIR:-$repo/../shared}" --work "$work" --report "$report" --command "$command_line"
