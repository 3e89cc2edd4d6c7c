#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# radiance-io against hostile input and failing outputs. One case per call, so each is its own
# ctest test:  cli_hostile.sh RADIANCE_IO CASE
#   truncated     every prefix of a picture: exit 1, the message names the file and a byte offset
#   bomb          huge dimensions in a tiny file: exit 1 with the file and offset, at once
#   full_disk     encoding to /dev/full: exit 1 with the system's reason
#   closed_pipe   decoding to a pipe whose reader has gone: exit 1 reporting EPIPE, not death by
#                 SIGPIPE
#   memory_limit  an old-RLE bomb (2^28 pixels in 20 bytes) under ulimit -v: exit 1 with a message,
#                 not an abort (skipped under ASan, which needs its own address space)
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../support/strict.sh"
tool=$1
case_name=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*"; exit 1; }

# A 20x3 picture of varied values (1, .5, .25, 2 cycling), written by the tool itself.
make_picture() {
  local out=$1 width=${2:-20} height=${3:-3}
  local n=$((width * height * 3)) i
  : >"$work/in.f32"
  for ((i = 0; i < n; i++)); do
    case $((i % 4)) in
      0) printf '\x00\x00\x80\x3f' ;; 1) printf '\x00\x00\x00\x3f' ;;
      2) printf '\x00\x00\x80\x3e' ;; 3) printf '\x00\x00\x00\x40' ;;
    esac
  done >>"$work/in.f32"
  "$tool" encode "$work/in.f32" "$width" "$height" "$out" || fail "could not encode a test picture"
}

# expect_failure DESCRIPTION PATTERN COMMAND...: exit status 1 and PATTERN (grep -E) on stderr.
expect_failure() {
  local what=$1 pattern=$2; shift 2
  "$@" 2>"$work/err" >/dev/null
  local status=$?
  [ "$status" -eq 1 ] || fail "$what: exit status $status, expected 1 ($(cat "$work/err"))"
  grep -Eq -- "$pattern" "$work/err" || fail "$what: message \"$(cat "$work/err")\" lacks /$pattern/"
}

case $case_name in
truncated)
  make_picture "$work/whole.hdr"
  size=$(stat -c %s "$work/whole.hdr")
  for ((n = 0; n < size; n++)); do
    head -c "$n" "$work/whole.hdr" >"$work/cut.hdr"
    expect_failure "cut to $n of $size bytes" "cut\.hdr.*byte [0-9]+" \
      "$tool" decode "$work/cut.hdr" "$work/out.f32"
  done
  "$tool" decode "$work/whole.hdr" "$work/out.f32" || fail "the whole picture did not decode"
  echo "all $size prefixes refused"
  ;;
bomb)
  printf '#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2000000000 +X 2000000000\n\x80\x80\x80\x81' >"$work/bomb.hdr"
  expect_failure "huge dimensions" "bomb\.hdr: byte 35" "$tool" decode "$work/bomb.hdr" "$work/out.f32"
  expect_failure "huge dimensions (info)" "bomb\.hdr: byte 35" "$tool" info "$work/bomb.hdr"
  echo "refused: $(cat "$work/err")"
  ;;
full_disk)
  [ -w /dev/full ] || missing "a writable /dev/full"
  make_picture "$work/p.hdr"
  expect_failure "encode to /dev/full" "/dev/full.*No space left" "$tool" encode "$work/in.f32" 20 3 /dev/full
  expect_failure "decode to /dev/full" "/dev/full.*No space left" "$tool" decode "$work/p.hdr" /dev/full
  echo "refused: $(cat "$work/err")"
  ;;
closed_pipe)
  make_picture "$work/big.hdr" 400 200  # 960 KB of floats: more than a pipe buffer
  "$tool" decode "$work/big.hdr" - 2>"$work/err" | head -c 10 >/dev/null
  status=${PIPESTATUS[0]}
  [ "$status" -eq 1 ] || fail "decode into a closed pipe: exit status $status, expected 1 (141 is death by SIGPIPE)"
  grep -q "Broken pipe" "$work/err" || fail "decode into a closed pipe: message \"$(cat "$work/err")\""
  echo "reported: $(cat "$work/err")"
  ;;
memory_limit)
  printf '#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 268435456\n\x80\x40\x20\x81\x01\x01\x01\xff\x01\x01\x01\xff\x01\x01\x01\xff\x01\x01\x01\x0f' >"$work/oldrle.hdr"
  (ulimit -v 1048576 && exec "$tool" decode "$work/oldrle.hdr" "$work/out.f32") 2>"$work/err"
  status=$?
  [ "$status" -eq 1 ] || fail "old-RLE bomb under a 1 GB address-space limit: exit status $status ($(cat "$work/err"))"
  grep -q "oldrle\.hdr" "$work/err" || fail "old-RLE bomb: message \"$(cat "$work/err")\" does not name the file"
  echo "refused: $(cat "$work/err")"
  ;;
*)
  fail "unknown case $case_name"
  ;;
esac
