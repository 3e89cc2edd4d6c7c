#!/usr/bin/env bash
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

build/lib/cli/radiance-io info "$out/sample.hdr"
