#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# radiance-io's command line: help, version, usage errors and how it reads numbers. One case per
# call, so each is its own ctest test:  cli_usage.sh RADIANCE_IO SOURCE_DIR CASE [ocio]
#   help          --help of the program and of every command exits 0 and names the arguments and
#                 options the README documents, as --help-all does (ocio: the build has ocio-config)
#   version       --version prints the version of the top CMakeLists.txt's project() line
#   usage_errors  unknown options and commands, missing and extra arguments: exit 2, nothing on
#                 stdout, a message on stderr naming the command and what is wrong
#   numbers       counts and sizes are decimal ("010" is ten, "0x4" is refused), negative
#                 chromaticities are numbers, not options, and --header takes one line each time
# RADIANCE_EMULATOR, when set, is the command that runs RADIANCE_IO (qemu for a cross build).
set -uo pipefail
tool=$1
source_dir=$2
case_name=$3
with_ocio=${4:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*"; exit 1; }

# run ARGS...: the tool's exit status in $status, its output in $work/out and $work/err.
run() {
  ${RADIANCE_EMULATOR:-} "$tool" "$@" >"$work/out" 2>"$work/err"
  status=$?
}

# expect_usage_error WANTED ARGS...: exit 2, empty stdout, WANTED (fixed strings) on stderr.
expect_usage_error() {
  local wanted=$1; shift
  run "$@"
  [ "$status" -eq 2 ] || fail "radiance-io $*: exit status $status, expected 2 ($(cat "$work/err"))"
  [ ! -s "$work/out" ] || fail "radiance-io $*: printed on stdout: $(cat "$work/out")"
  grep -qF -- "$wanted" "$work/err" || fail "radiance-io $*: message \"$(cat "$work/err")\" lacks \"$wanted\""
}

# RGB float32 pixels, all 1.0: floats WIDTH HEIGHT OUT
floats() {
  local n=$(($1 * $2 * 3)) i
  for ((i = 0; i < n; i++)); do printf '\x00\x00\x80\x3f'; done >"$3"
}

# What the README's command table says each command takes.
declare -A documented=(
  [info]="FILE --json"
  [decode]="PICTURE OUT.f32 --no-offset --threads"
  [encode]="IN.f32 WIDTH HEIGHT OUT.hdr --xyze --spectral --resolution --min-rle --threads --header"
  [colourspace]="PICTURE"
  [octree-copy]="IN.oct OUT.oct --frozen --prune"
)
[ "$with_ocio" = ocio ] && documented[ocio-config]="--base --add --add-picture --add-primaries -o"

case $case_name in
help)
  run --help
  [ "$status" -eq 0 ] || fail "radiance-io --help: exit status $status"
  for command in "${!documented[@]}"; do
    grep -qw -- "$command" "$work/out" || fail "radiance-io --help does not list $command"
  done
  for command in "${!documented[@]}"; do
    for form in --help -h; do
      run "$command" "$form"
      [ "$status" -eq 0 ] || fail "radiance-io $command $form: exit status $status ($(cat "$work/err"))"
      [ ! -s "$work/err" ] || fail "radiance-io $command $form: printed on stderr: $(cat "$work/err")"
      grep -qF -- "radiance-io $command" "$work/out" || fail "radiance-io $command $form does not name the command"
      for word in ${documented[$command]}; do
        grep -qE -- "(^|[^-[:alnum:]])$word([^-[:alnum:]]|$)" "$work/out" ||
          fail "radiance-io $command $form does not name $word: $(cat "$work/out")"
      done
    done
  done
  # --help-all, which the manual page is made from, holds every command's arguments and options.
  run --help-all
  [ "$status" -eq 0 ] || fail "radiance-io --help-all: exit status $status"
  for command in "${!documented[@]}"; do
    for word in $command ${documented[$command]}; do
      grep -qE -- "(^|[^-[:alnum:]])$word([^-[:alnum:]]|$)" "$work/out" ||
        fail "radiance-io --help-all does not name $word of $command"
    done
  done
  echo "help of the program and ${#documented[@]} commands, and --help-all"
  ;;
version)
  # The version as the top CMakeLists.txt states it, read here without CMake.
  version=$(sed -n 's/^project([A-Za-z_]* VERSION \([0-9][0-9.]*\).*/\1/p' "$source_dir/CMakeLists.txt")
  [ -n "$version" ] || fail "no project(... VERSION x.y.z ...) line in $source_dir/CMakeLists.txt"
  run --version
  [ "$status" -eq 0 ] || fail "radiance-io --version: exit status $status"
  [ "$(cat "$work/out")" = "radiance-io $version" ] ||
    fail "radiance-io --version printed \"$(cat "$work/out")\", expected \"radiance-io $version\""
  echo "radiance-io $version"
  ;;
usage_errors)
  floats 2 1 "$work/in.f32"
  for command in "${!documented[@]}"; do
    expect_usage_error "--no-such-option" "$command" --no-such-option
    expect_usage_error "radiance-io $command" "$command" --no-such-option
  done
  run
  [ "$status" -eq 2 ] || fail "radiance-io without arguments: exit status $status, expected 2"
  grep -qw info "$work/err" || fail "radiance-io without arguments: no usage on stderr: $(cat "$work/err")"
  expect_usage_error "frobnicate" frobnicate "$work/in.f32"
  expect_usage_error "--frobnicate" --frobnicate
  expect_usage_error "FILE" info
  expect_usage_error "OUT.f32" decode "$work/in.hdr"
  expect_usage_error "HEIGHT" encode "$work/in.f32" 2
  expect_usage_error "four" encode "$work/in.f32" four 1 "$work/out.hdr"
  expect_usage_error "extra.hdr" info "$work/in.hdr" "$work/extra.hdr"
  expect_usage_error "--threads" decode "$work/in.hdr" "$work/out.f32" --threads
  expect_usage_error "--resolution" encode "$work/in.f32" 2 1 "$work/out.hdr" --resolution "-Y -Y"
  expect_usage_error "--spectral" encode "$work/in.f32" 2 1 "$work/out.hdr" --spectral 0
  expect_usage_error "--xyze" encode "$work/in.f32" 2 1 "$work/out.hdr" --xyze --spectral 3
  expect_usage_error "eight" colourspace 0.64 0.33 0.3 0.6
  [ ! -e "$work/out.hdr" ] || fail "a refused encode wrote $work/out.hdr"
  echo "usage errors: exit 2 with a message"
  ;;
numbers)
  floats 10 1 "$work/ten.f32"
  run encode "$work/ten.f32" 010 1 "$work/ten.hdr"
  [ "$status" -eq 0 ] || fail "encode WIDTH 010 (ten): exit status $status ($(cat "$work/err"))"
  run info "$work/ten.hdr"
  grep -q "size *10 x 1" "$work/out" || fail "encode WIDTH 010 made: $(cat "$work/out")"
  expect_usage_error "0x4" encode "$work/ten.f32" 0x4 1 "$work/hex.hdr"
  expect_usage_error "-1" decode "$work/ten.hdr" "$work/ten.out" --threads -1
  expect_usage_error "4097" decode "$work/ten.hdr" "$work/ten.out" --threads 4097
  run decode "$work/ten.hdr" - --threads 2
  [ "$status" -eq 0 ] && [ "$(stat -c %s "$work/out")" -eq 120 ] ||
    fail "decode --threads 2: exit status $status, $(stat -c %s "$work/out") bytes"
  # ACES AP0's blue primary has a negative y: a number, not an option.
  run colourspace 0.7347 0.2653 0 1 0.0001 -0.077 0.32168 0.33767
  [ "$status" -eq 0 ] && grep -q "^colourspace: " "$work/out" ||
    fail "colourspace with a negative chromaticity: exit status $status ($(cat "$work/err"))"
  # Each --header takes one line, even one that looks like a file name; the others stay arguments.
  run encode --header "first line" "$work/ten.f32" 10 1 --header second.hdr "$work/lines.hdr"
  [ "$status" -eq 0 ] || fail "encode with --header twice: exit status $status ($(cat "$work/err"))"
  run info "$work/lines.hdr"
  grep -qx "    first line" "$work/out" && grep -qx "    second.hdr" "$work/out" ||
    fail "encode --header lines: $(cat "$work/out")"
  echo "decimal counts and sizes, negative chromaticities, one line per --header"
  ;;
*)
  fail "unknown case $case_name"
  ;;
esac
