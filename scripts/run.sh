#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The main job: build, render a sample Radiance picture with Radiance's rpict, convert it to
# OpenEXR with oiiotool through this project's plugin, and show the metadata that came across.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$repo/scripts/setup.sh"
cd "$repo"
cmake -S . -B build -G Ninja -DRADIANCE_PYTHON="$RADIANCE_PYTHON" >/dev/null
cmake --build build -j "$(nproc)"

out="$repo/build/sample"
mkdir -p "$out"
export RAYPATH=".:$(dirname "$RADIANCE_BIN")/lib"
"$RADIANCE_BIN/oconv" "$repo/scripts/sample/scene.rad" > "$out/scene.oct"
"$RADIANCE_BIN/rpict" -vp 0 -3.5 1.1 -vd 0 1 -0.1 -vu 0 0 1 -vh 50 -vv 38 -x 320 -y 240 \
  -ab 1 -ad 256 -as 64 "$out/scene.oct" > "$out/sample.hdr"

# OIIO_LIBRARY_PATH lets OIIO find the plugin; the preload library makes the plugin, not OIIO's
# builtin hdr reader, the one that reads .hdr files (plugin/README.md explains why both).
export OIIO_LIBRARY_PATH="$repo/build/plugin"
preload="$repo/build/plugin/libradiance_oiio_preload.so"
LD_PRELOAD="$preload" oiiotool "$out/sample.hdr" -o "$out/sample.exr"
echo "== $out/sample.hdr, read by the radiance plugin"
LD_PRELOAD="$preload" iinfo -v "$out/sample.hdr"
echo "== $out/sample.exr"
iinfo -v "$out/sample.exr"
