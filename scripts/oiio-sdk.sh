#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# OpenImageIO 3.x SDKs (PyPI's wheels plus headers of the same version, made by
# ../shared/oiio-sdk/make-sdk.sh) and builds of this project for them. Sourced by test.sh; source it
# yourself to build for a 3.x OIIO the same way, e.g. for the benchmark:
#   source scripts/oiio-sdk.sh
#   oiio_build 3.2.2.0                    # build-oiio-3.2.2.0/, everything, for OIIO 3.2.2
#   source "$(oiio_sdk 3.2.2.0)/env.sh"   # that OIIO's oiiotool, idiff and Python module
# SDKs are kept in $RADIANCE_OIIO_SDK_CACHE (default .oiio-sdk/ in the clone, which git
# ignores), one folder per version; point several clones at one folder to share them.
# RADIANCE_PYTHON (setup.sh sets it; default python3) is the Python with pip that fetches wheels.
oiio_sdk_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
oiio_sdk_versions=(3.0.21.0 3.2.2.0)

# oiio_sdk VERSION: the SDK's prefix, made first if it is not there (a few seconds, 10 MB from PyPI).
oiio_sdk() {
  local version=$1 cache=${RADIANCE_OIIO_SDK_CACHE:-$oiio_sdk_repo/.oiio-sdk}
  local prefix=$cache/$version make_sdk=$oiio_sdk_repo/../shared/oiio-sdk/make-sdk.sh
  if ! "$prefix/bin/oiiotool" --version >/dev/null 2>&1; then
    [ -x "$make_sdk" ] || [ -f "$make_sdk" ] ||
      { echo "oiio-sdk: $make_sdk not found (../shared beside the clone)" >&2; return 1; }
    echo "oiio-sdk: making OpenImageIO $version in $prefix" >&2
    mkdir -p "$cache"
    PYTHON=${RADIANCE_PYTHON:-python3} bash "$make_sdk" "$version" "$prefix" >&2 || return 1
  fi
  echo "$prefix"
}

# oiio_configure VERSION [cmake arguments...]: configure build-oiio-VERSION for that OIIO.
oiio_configure() {
  local version=$1 prefix; shift
  prefix=$(oiio_sdk "$version") || return 1
  cmake -S "$oiio_sdk_repo" -B "$oiio_sdk_repo/build-oiio-$version" -G Ninja -DRADIANCE_WERROR=ON \
    -DRADIANCE_PYTHON="${RADIANCE_PYTHON:-python3}" \
    -DOpenImageIO_DIR="$prefix/lib/cmake/OpenImageIO" "$@" >/dev/null
}

# oiio_build VERSION [cmake --build arguments...]: configure and build build-oiio-VERSION.
oiio_build() {
  local version=$1; shift
  oiio_configure "$version" && cmake --build "$oiio_sdk_repo/build-oiio-$version" -j "$(nproc)" "$@"
}
