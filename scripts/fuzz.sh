#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz in build-fuzz/ (clang) and runs each on a copy of
# its seed corpus (docs/reliability.md "Fuzzing").
#   scripts/fuzz.sh [SECONDS]   SECONDS per harness (default 60); FUZZ_HARNESSES="fuzz_law ..." picks some
# Prints each harness's executions and exit status; exits 1 when any found a crash, a hang, a leak or
# an unexpected exception (the input in build-fuzz/artifacts/, the log in build-fuzz/logs/).
# Installs nothing: needs clang and libclang-rt (scripts/install-deps.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds="${1:-60}"
case "$seconds" in ''|*[!0-9]*) echo "fuzz: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac
dir=build-fuzz
read -r -a harnesses <<< "${FUZZ_HARNESSES:-fuzz_case fuzz_law fuzz_packing_csv fuzz_checkpoint}"

# CDEM_NATIVE off: clang's AVX-512 <experimental/simd> miscomputes the law blocks (tests/fuzz/CMakeLists.txt).
cmake -S . -B "$dir" -G Ninja -DCMAKE_CXX_COMPILER="${CXX_FUZZ:-clang++}" -DCDEM_FUZZ=ON -DCDEM_TESTS=OFF \
  -DCDEM_BENCHMARKS=OFF -DCDEM_NATIVE=OFF >/dev/null
ninja -C "$dir" ${FUZZ_JOBS:+-j "$FUZZ_JOBS"} "${harnesses[@]}"

mkdir -p "$dir/artifacts" "$dir/logs"
failed=0
for h in "${harnesses[@]}"; do
  # A copy, so that the inputs a run adds never reach the committed corpus.
  work="$dir/corpus/$h"
  rm -rf "$work" && mkdir -p "$work" && cp tests/fuzz/corpus/"$h"/* "$work"/
  [ "$h" = fuzz_checkpoint ] && CDEM_FUZZ_WRITE_SEED="$work/small.ckpt" "$dir/$h"  # the current format's
  extra=()
  case "$h" in fuzz_case|fuzz_law) extra=(-dict=tests/fuzz/yaml.dict) ;; esac
  log="$dir/logs/$h.log"
  status=0
  "$dir/$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$dir/artifacts/$h-" "${extra[@]}" "$work" >"$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  echo "fuzz: $h: ${execs:-?} executions in ${seconds} s, exit status $status"
  if [ "$status" -ne 0 ]; then
    failed=1
    tail -n 40 "$log" >&2
    grep -ho "Test unit written to .*" "$log" >&2 || true
  fi
done
exit "$failed"
