#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The benchmark (speed, memory and error against OpenImageIO's builtin hdr, Radiance's pvalue and
# OpenEXR; depth and normal maps against Radiance's rcode_depth and rcode_norm): builds Release in
# build-bench/, makes the inputs there, runs every peer and writes the report.
#   scripts/bench.sh           full run; the report goes to tests/bench/report/ (commit it only
#                              from a quiet machine)
#   scripts/bench.sh --quick   tiny inputs, short runs, report in build-bench/bench-quick/report
# Extra arguments go to tests/bench/bench.py (--repetitions N, --min-time S, --only a,b) and, for
# those it does not know, to radiance-bench (--benchmark_filter=REGEX and Google Benchmark's other
# flags). RADIANCE_SHARED_DIR names the shared/ folder when it is not ../shared.
#
# Besides Debian's OIIO 2.4.7, the plugin is measured against the builtin hdr of each OIIO in
# bench_oiio_versions, in a process of that OIIO (a Release build in build-bench-oiio-VERSION/, the
# SDK from scripts/oiio-sdk.sh).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$repo/scripts/setup.sh"
source "$repo/scripts/oiio-sdk.sh"
cd "$repo"
command_line="scripts/bench.sh${*:+ $*}"
bench_oiio_versions=(3.2.2.0)

build_bench() {  # build_dir, extra cmake arguments...
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRADIANCE_PYTHON="$RADIANCE_PYTHON" \
    "$@" >/dev/null
  cmake --build "$dir" -j "$(nproc)" --target radiance-bench radiance_imageio
}
build=build-bench
build_bench "$build"
others=()
for version in "${bench_oiio_versions[@]}"; do
  build_bench "$build-oiio-$version" -DOpenImageIO_DIR="$(oiio_sdk "$version")/lib/cmake/OpenImageIO"
  others+=(--oiio "$build-oiio-$version/tests/bench/radiance-bench" "$build-oiio-$version/plugin")
done

if [ "${1:-}" = "--quick" ]; then
  work="$build/bench-quick" report="$build/bench-quick/report"
else
  work="$build/bench" report="tests/bench/report"
fi
exec "$RADIANCE_PYTHON" tests/bench/bench.py "$@" "${others[@]}" \
  --bench "$build/tests/bench/radiance-bench" --plugin-dir "$build/plugin" \
  --shared "${RADIANCE_SHARED_DIR:-$repo/../shared}" --work "$work" --report "$report" --command "$command_line"
