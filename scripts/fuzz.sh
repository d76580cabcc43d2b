#!/usr/bin/env bash
# Fuzzes every parser of outside data: configures and builds the libFuzzer harnesses of tests/fuzz/
# with clang, AddressSanitizer and UBSan in build-fuzz/ (GUI, tests and benchmarks off), then runs
# each for a bounded time from its seed corpus (tests/fuzz/corpus/<harness>/, never written to;
# the inputs it finds go to build-fuzz/fuzz/<harness>/corpus/). Prints per harness the executions
# and the coverage; exits 1 on any crash, leak, timeout or sanitizer report, printing the path of
# the input that caused it (kept in build-fuzz/fuzz/<harness>/artifacts/).
#
# Usage: scripts/fuzz.sh [--seconds N] [--seed N] [--no-build] [HARNESS ...]   (default: 20 s each,
# every harness, a random seed; --seed fixes libFuzzer's random seed, so that a run from the same
# corpus tries the same inputs in the same order, as far as the time allows: CI's runs repeat
# what was tried here; --no-build runs what build-fuzz/ holds)
# Environment: SV_FUZZ_BUILD_DIR (default build-fuzz), SV_JOBS (default: all cores).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SV_FUZZ_BUILD_DIR:-$root/build-fuzz}
jobs=${SV_JOBS:-$(nproc)}
seconds=20
seed=0  # libFuzzer: 0 picks a random seed
build_first=1
harnesses=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=${2:?--seconds needs a number}; shift 2 ;;
    --seconds=*) seconds=${1#--seconds=}; shift ;;
    --seed) seed=${2:?--seed needs a number}; shift 2 ;;
    --seed=*) seed=${1#--seed=}; shift ;;
    --no-build) build_first=0; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) harnesses+=("$1"); shift ;;
  esac
done
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then echo "fuzz.sh: --seconds: expected a positive integer, got '$seconds'" >&2; exit 2; fi
if ! [[ "$seed" =~ ^[0-9]+$ ]]; then echo "fuzz.sh: --seed: expected a whole number, got '$seed'" >&2; exit 2; fi
if [ ${#harnesses[@]} -eq 0 ]; then
  for d in "$root"/tests/fuzz/corpus/*/; do harnesses+=("$(basename "$d")"); done
fi

start=$(date +%s)
if [ "$build_first" = 1 ] && [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_CXX_COMPILER=clang++ \
    -DSV_BUILD_FUZZERS=ON -DSV_BUILD_GUI=OFF -DSV_BUILD_TESTS=OFF -DSV_BUILD_BENCHMARKS=OFF >/dev/null
fi
if [ "$build_first" = 1 ]; then cmake --build "$build" --target "${harnesses[@]}" -j "$jobs"; fi
built=$(date +%s)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=0
printf '%-28s %12s %8s %8s  %s\n' harness executions cov ft result
for h in "${harnesses[@]}"; do
  seeds="$root/tests/fuzz/corpus/$h"
  out="$build/fuzz/$h"
  if [ ! -d "$seeds" ]; then echo "fuzz.sh: $h: no seed corpus $seeds" >&2; exit 2; fi
  mkdir -p "$out/corpus" "$out/artifacts"
  rc=0
  "$build/tests/fuzz/$h" -max_total_time="$seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/" "$out/corpus" "$seeds" >"$out/log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/log" | tail -1)
  cov=$( (grep -o 'cov: [0-9]*' "$out/log" || true) | tail -1 | cut -d' ' -f2)
  ft=$( (grep -o 'ft: [0-9]*' "$out/log" || true) | tail -1 | cut -d' ' -f2)
  result=ok
  if [ "$rc" -ne 0 ] || grep -qE '^==[0-9]+==ERROR|runtime error:|fuzz check failed' "$out/log"; then
    result="FAILED (exit $rc; log $out/log)"
    failed=1
  fi
  printf '%-28s %12s %8s %8s  %s\n' "$h" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$result"
  if [ "$result" != ok ]; then
    (grep -E 'ERROR:|runtime error:|fuzz check failed|SUMMARY' "$out/log" || true) | head -5 | sed 's/^/    /'
    for a in $(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$out/log"); do echo "    input: $a"; done
  fi
done
end=$(date +%s)
echo "build $((built - start)) s, fuzzing $((end - built)) s, total $((end - start)) s"
exit $failed
