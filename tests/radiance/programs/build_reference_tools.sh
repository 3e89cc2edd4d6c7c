#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Build Radiance's own layer tools (rcode_depth, rcode_norm, rcode_ident, vwright, rtpict, rxpict)
# from the shared folder's unmodified sources into OUT, once: the tests that compare the render
# layers with Radiance's encoders and decoders need them, and pyradiance does not carry them.
#   build_reference_tools.sh SHARED OUT
set -euo pipefail
shared=$1
out=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../../support/strict.sh"
build="$shared/tools/radiance-ref/build.sh"
[ -f "$build" ] || missing "Radiance's reference tools: $build not found (set RADIANCE_SHARED_DIR)"
done=1
for tool in rcode_depth rcode_norm rcode_ident vwright rtpict rxpict; do
  [ -x "$out/bin/$tool" ] || done=0
done
if [ $done = 1 ] && [ "$out/bin/rxpict" -nt "$build" ]; then
  echo "reference tools: already built in $out/bin"
  exit 0
fi
echo "reference tools: building into $out (about 30 s)"
mkdir -p "$out"
log="$out/build.log"
if ! OUT="$out" JOBS=2 bash "$build" all >"$log" 2>&1; then
  tail -n 30 "$log"
  echo "FAIL: building Radiance's reference tools failed (log: $log)"
  exit 1
fi
echo "reference tools: built $(ls "$out/bin" | tr '\n' ' ')"
