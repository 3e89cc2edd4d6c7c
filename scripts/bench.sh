#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The benchmark of issue 4 (speed and error against OpenImageIO's builtin hdr, Radiance's pvalue
# and OpenEXR): builds Release in build-bench/, makes the inputs there, runs every peer interleaved
# and writes the report.
#   scripts/bench.sh           full run; the report goes to tests/bench/report/ (commit it)
#   scripts/bench.sh --quick   tiny inputs, one run each, report in build-bench/bench-quick/report
#                              (for CI: catches breakage, asserts no time)
# Extra arguments go to tests/bench/bench_driver.py (e.g. --rounds 5, --only render_4k).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$repo/scripts/setup.sh"
cd "$repo"
command_line="scripts/bench.sh${*:+ $*}"

mode=full
if [ "${1:-}" = "--quick" ]; then mode=quick; shift; fi

# matplotlib draws the plot; the venv gets it on first use.
if ! "$RADIANCE_PYTHON" -c 'import matplotlib' 2>/dev/null; then
  echo "bench: installing matplotlib into the venv"
  "$RADIANCE_PYTHON" -m pip install -q --disable-pip-version-check matplotlib
fi

build=build-bench
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DRADIANCE_PYTHON="$RADIANCE_PYTHON" >/dev/null
cmake --build "$build" -j "$(nproc)" --target radiance-bench
# The plugin is measured when it builds; without it the report says so and the rest still runs.
plugin_dir="$build/plugin"
if ! cmake --build "$build" -j "$(nproc)" --target radiance_imageio; then
  echo "bench: the plugin did not build; its rows are left out" >&2
  plugin_dir=""
fi

if [ "$mode" = quick ]; then
  work="$build/bench-quick" report="$build/bench-quick/report" extra=(--quick)
else
  work="$build/bench" report="tests/bench/report" extra=()
fi
exec "$RADIANCE_PYTHON" tests/bench/bench_driver.py "${extra[@]}" "$@" \
  --bench "$build/tests/bench/radiance-bench" --plugin-dir "$plugin_dir" \
  --shared "$repo/../shared" --work "$work" --report "$report" --command "$command_line"
