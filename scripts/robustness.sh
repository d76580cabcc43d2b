#!/usr/bin/env bash
# The robustness checks CI runs after the test suite (docs/robustness.md), each failing the run on
# any finding:
#   memory    20000 frames through the pipeline: resident memory flat (bench/long_run_memory.cpp)
#   gui       the GUI looping a recording under Xvfb for 10 minutes: memory flat (gui_memory.sh);
#             runs in the background while the stages below run
#   fuzz      every parser's libFuzzer harness for 20 s (fuzz.sh)
#   asan      the whole suite under ASan + UBSan + LSan and the CLI's commands under it (sanitize.sh)
#   tsan      the threaded tests under TSan (sanitize.sh)
#   sanitize  asan and tsan
# Usage: scripts/robustness.sh [STAGE...] (default: all, in that order). Needs a built tree
# (scripts/build.sh). Environment: SV_GUI_SECONDS (600), SV_FUZZ_SECONDS (20), SV_FUZZ_SEED (1; 0 is
# random), SV_LONG_RUN_FRAMES (20000).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SV_BUILD_DIR:-$root/build}
stages=("$@")
[ ${#stages[@]} = 0 ] && stages=(memory gui fuzz sanitize)
want() { local s; for s in "${stages[@]}"; do [ "$s" = "$1" ] && return 0; done; return 1; }
for s in "${stages[@]}"; do
  case $s in memory | gui | fuzz | asan | tsan | sanitize) ;; *) echo "robustness: unknown stage '$s' (memory, gui, fuzz, asan, tsan, sanitize)" >&2; exit 2 ;; esac
done
"$root/scripts/build.sh" >/dev/null || { echo "robustness: the build failed" >&2; exit 1; }
failed=()
work=$(mktemp -d)
gui_pid=
trap '[ -n "$gui_pid" ] && kill "$gui_pid" 2>/dev/null; rm -rf "$work"' EXIT
stage() { echo "== robustness: $1 ($(date +%H:%M:%S))" >&2; }

if want memory; then
  stage "memory: ${SV_LONG_RUN_FRAMES:-20000} frames through the pipeline"
  "$build/app/soccer-vision-cli" synth --out "$work/rec" --frames 40 --seed 7 --variety some >/dev/null &&
    "$build/bench/sv_long_run_memory" "$work/rec" --frames "${SV_LONG_RUN_FRAMES:-20000}" --every 2000 ||
    failed+=(memory)
fi
if want gui; then
  stage "gui: ${SV_GUI_SECONDS:-600} s of the GUI in a loop (in the background)"
  "$root/scripts/gui_memory.sh" --seconds "${SV_GUI_SECONDS:-600}" --every 20 >"$work/gui.log" 2>&1 &
  gui_pid=$!
fi
if want fuzz; then
  stage "fuzz: ${SV_FUZZ_SECONDS:-20} s per harness"
  "$root/scripts/fuzz.sh" --seconds "${SV_FUZZ_SECONDS:-20}" --seed "${SV_FUZZ_SEED:-1}" || failed+=(fuzz)
fi
if want sanitize || { want asan && want tsan; }; then
  stage "sanitize: asan and tsan"
  "$root/scripts/sanitize.sh" || failed+=(sanitize)
elif want asan; then
  stage "asan"
  "$root/scripts/sanitize.sh" --asan-only || failed+=(asan)
elif want tsan; then
  stage "tsan"
  "$root/scripts/sanitize.sh" --tsan-only || failed+=(tsan)
fi
if [ -n "$gui_pid" ]; then
  wait "$gui_pid" || failed+=(gui)
  gui_pid=
  cat "$work/gui.log" >&2
fi
if [ ${#failed[@]} -gt 0 ]; then
  echo "robustness: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "robustness: all passed (${stages[*]})" >&2
