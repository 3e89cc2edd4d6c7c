#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Run one libFuzzer binary for the fuzz smoke test, keeping its whole output in LOG and printing
# the figures a report needs (executions, coverage, features, new inputs) as the last line.
#   run_fuzzer.sh LOG FUZZER ARGS...
# An argument "shared:DIR" names a seed folder of the shared corpus: passed on as DIR when it
# exists, else left out, or the run fails in strict mode (tests/support/strict.sh).
# The exit status is the fuzzer's: non-zero when it found a crash, leak or broken property.
set -uo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../support/strict.sh"
log=$1; shift
args=()
for a in "$@"; do
  if [[ $a == shared:* ]]; then
    dir=${a#shared:}
    if [ -d "$dir" ]; then args+=("$dir")
    elif radiance_strict; then missing "shared seed folder $dir"
    else echo "note: shared seed folder $dir is not there; left out"
    fi
  else
    args+=("$a")
  fi
done
set -- "${args[@]}"
mkdir -p "$(dirname "$log")"
nice -n 10 "$@" >"$log" 2>&1
status=$?
tail -n 40 "$log"
done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1)
execs=$(grep -E '^stat::number_of_executed_units:' "$log" | awk '{print $2}')
echo "fuzz summary: $(basename "$1") status=$status execs=${execs:-?} ${done_line:-no DONE line}"
exit $status
