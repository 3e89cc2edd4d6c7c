#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test command: installs what is missing, builds with warnings fatal, runs the whole ctest
# suite against Debian's OpenImageIO 2.4.7, then builds for OIIO 3.0.21 and 3.2.2 (PyPI's wheels,
# scripts/oiio-sdk.sh) and runs every test labelled "oiio" there too, then builds again with
# AddressSanitizer + UndefinedBehaviorSanitizer and runs the suite there, then a short libFuzzer
# smoke run of every fuzz target (clang, scripts/fuzz.sh), then cross-builds the library,
# radiance-io and the unit tests for aarch64 and runs the unit tests under qemu-aarch64. Each stage
# prints what it took.
#   scripts/test.sh           everything
#   scripts/test.sh --quick   the normal build and its tests, and the OIIO 3.x stages
# RADIANCE_OIIO_SDK_CACHE=DIR keeps the 3.x SDKs in DIR instead of .oiio-sdk/ in the clone.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$repo/scripts/setup.sh"
source "$repo/scripts/oiio-sdk.sh"
cd "$repo"
jobs=$(nproc)
# The builds for each OIIO compile the same library: ccache (installed by setup.sh) compiles it
# once. Paths under the clone are made relative, so every build folder shares the entries.
export CMAKE_CXX_COMPILER_LAUNCHER=ccache CCACHE_BASEDIR=$repo
export CCACHE_DIR=${CCACHE_DIR:-$repo/.ccache}
bash scripts/format.sh --check

stage() {  # name, command...: run it and say how long it took
  local name=$1 start=$SECONDS; shift
  "$@"
  echo "test.sh: stage '$name' took $((SECONDS - start)) s"
}

build_and_test() {  # build_dir, extra cmake arguments...
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja -DRADIANCE_WERROR=ON -DRADIANCE_PYTHON="$RADIANCE_PYTHON" "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" -LE stress
}

# The same source for another OIIO: every test that faces OIIO carries the label "oiio"
# (tests/README.md), so new ones run on every version without being listed here.
oiio_version_tests() {  # version
  oiio_build "$1"
  ctest --test-dir "build-oiio-$1" --output-on-failure -j "$jobs" -L oiio -LE stress
}

# aarch64 Linux: Debian's cross compiler, GoogleTest built from its sources, and the unit tests
# (all that needs neither OpenImageIO nor Radiance's programs) run through qemu-aarch64 by ctest,
# as cmake/toolchain-aarch64-linux-gnu.cmake says. There only the portable code of the pixel and
# scanline kernels is built: the x86 builds' simd_levels_test holds SSE2 and AVX2 to its bytes.
cross_build_and_test() {
  cmake -S . -B build-aarch64 -G Ninja -DRADIANCE_WERROR=ON \
    -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-aarch64-linux-gnu.cmake -DRADIANCE_UNIT_TESTS_ONLY=ON \
    -DRADIANCE_BUILD_PLUGIN=OFF -DRADIANCE_GTEST_SOURCE_DIR=/usr/src/googletest >/dev/null
  cmake --build build-aarch64 -j "$jobs"
  ctest --test-dir build-aarch64 --output-on-failure -j "$jobs" -L unit
}

stage "build and test, OIIO 2.4.7" build_and_test build -DCMAKE_BUILD_TYPE=RelWithDebInfo
for version in "${oiio_sdk_versions[@]}"; do
  stage "build and test, OIIO $version" oiio_version_tests "$version"
done
if [ "${1:-}" != "--quick" ]; then
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    stage "sanitizers" build_and_test build-sanitize -DCMAKE_BUILD_TYPE=Debug -DRADIANCE_SANITIZE=ON
  FUZZ_JOBS=$jobs stage "fuzz" bash "$repo/scripts/fuzz.sh" 15
  stage "aarch64 cross build, unit tests under qemu" cross_build_and_test
fi
