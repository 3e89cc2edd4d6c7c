#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs what building and testing need, when it is missing: Debian packages (among them the
# aarch64 cross compiler, qemu-user to run what it builds, and GoogleTest's sources to build for
# it), and a Python venv with Radiance 6.0a's programs (pyradiance), numpy, matplotlib (the
# benchmark's plot) and colour-science (the outside reader of spectral EXRs). Sourced by run.sh and
# test.sh; afterwards RADIANCE_PYTHON names the venv's interpreter and RADIANCE_BIN Radiance's
# programs.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
packages=(build-essential cmake ninja-build pkg-config ccache python3 python3-venv
          libopenimageio-dev openimageio-tools python3-openimageio libopenexr-dev openexr
          libopencolorio-dev opencolorio-tools libgtest-dev
          libbenchmark-dev nlohmann-json3-dev libcli11-dev time
          clang-14 libclang-rt-14-dev clang-format-14
          dpkg-dev file lintian help2man
          g++-aarch64-linux-gnu qemu-user googletest locales)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

venv=${RADIANCE_VENV:-"$repo/.venv"}
# opencolorio: PyPI's OpenColorIO (with the built-in configs), the colour tests' independent OCIO;
# colour-science: the outside reader of spectral EXRs.
if ! "$venv/bin/python" -c 'import pyradiance, numpy, matplotlib, PyOpenColorIO, colour' \
    2>/dev/null; then
  echo "setup: preparing $venv with pyradiance 1.3.1, numpy, matplotlib, opencolorio 2.5.1 and" \
    "colour-science 0.4.7"
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check pyradiance==1.3.1 numpy matplotlib \
    opencolorio==2.5.1 colour-science==0.4.7
fi
export RADIANCE_PYTHON="$venv/bin/python"
RADIANCE_BIN=$("$RADIANCE_PYTHON" -c 'import os, pyradiance; print(os.path.join(os.path.dirname(pyradiance.__file__), "bin"))')
export RADIANCE_BIN
