#!/usr/bin/env bash
# The sanitizer runs (docs/robustness.md, "Sanitizers"):
#   build-asan/  AddressSanitizer + LeakSanitizer + UBSan (no recovery): the whole test suite, then
#                the CLI's main commands once each on a small rendered recording and the real frames.
#   build-tsan/  ThreadSanitizer: the GUI tests (live worker, BackgroundJob, QtConcurrent loads) and
#                the frame sources' tests (reconnecting source, fault-injecting source).
# Both trees are -O1 -g1 and build only the targets they run. Every sanitizer report is written to
# a log file (log_path), so a report in a child process whose exit code a test ignores still counts.
# Prints a summary; exits 1 on any failing test, failing command or sanitizer report.
# Usage: scripts/sanitize.sh [--asan-only | --tsan-only]
# Environment: SV_JOBS (default: all cores), SV_SANITIZE_LOGS (default: build-sanitize-logs/).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
run_asan=1
run_tsan=1
case "${1:-}" in
  "") ;;
  --asan-only) run_tsan=0 ;;
  --tsan-only) run_asan=0 ;;
  *) echo "sanitize.sh: unknown option '$1' (use --asan-only or --tsan-only)" >&2; exit 2 ;;
esac
jobs=${SV_JOBS:-$(nproc)}
logs=${SV_SANITIZE_LOGS:-$root/build-sanitize-logs}
supp=$root/tests/sanitizers
"$root/scripts/setup.sh" || exit 1
rm -rf "$logs"
mkdir -p "$logs"
summary=()
failed=0

note() { summary+=("$1"); echo "sanitize: $1" >&2; }

# configure DIR SANITIZER: a Debug tree at -O1 -g1 without the benchmarks.
configure() {
  [ -f "$1/build.ninja" ] && return 0
  cmake -S "$root" -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" \
    -DSV_SANITIZE="$2" -DSV_BUILD_BENCHMARKS=OFF >"$logs/$(basename "$1")-configure.log" 2>&1
}

# reports PREFIX: how many sanitizer report files the runs left.
reports() { find "$logs" -maxdepth 1 -name "$1.*" -type f -size +0 | wc -l; }

# cli NAME ARGS...: one CLI command under ASan; fails the run on a non-zero exit.
cli() {
  local name=$1
  shift
  "$asan/app/soccer-vision-cli" "$@" >"$logs/cli-$name.out" 2>"$logs/cli-$name.err"
  local rc=$?
  if [ $rc != 0 ]; then
    note "FAIL cli $name (exit $rc): $(tail -n 1 "$logs/cli-$name.err")"
    cli_failed=1
  fi
}

run_cli_commands() {
  local w=$logs/cli-work real=${SV_SHARED_DATA_DIR:-$root/../shared/data/real}
  cli_failed=0
  rm -rf "$w"
  mkdir -p "$w"
  cli synth synth --out "$w/rec" --frames 12 --seed 3
  cli detect detect --out "$w/det.jsonl" --quiet "$w/rec"
  cli evaluate evaluate --detections "$w/det.jsonl" --json "$w/rec"
  cli overlay overlay --out "$w/overlay" --truth --count 2 "$w/rec"
  cli bench bench --frames 4 --json "$w/rec"
  cli bench-undistort bench-undistort --repeats 1 --json
  cli demo demo --frames 4 --json
  cli config-defaults config-defaults
  cli config-check config-defaults --check "$root/resources/configs/paper.yaml"
  cli board board --board charuco:7x5 --square 0.03 --marker 0.022 --dpi 100 --out "$w/board.png"
  if "$asan/tests/sv_cli_fixtures" "$w/fix" >"$logs/cli-fixtures.out" 2>&1; then
    cli calibrate-intrinsics calibrate-intrinsics --board 7x5 --square 0.03 --model plumb_bob \
      --out "$w/camera.yaml" --ros "$w/ros.yaml" --json "$w/fix/boards/"*.png
    cli calibrate-kinematics-hill calibrate-kinematics --samples "$w/fix/clicks/samples.json" --method hill --json
    cli calibrate-kinematics calibrate-kinematics --samples "$w/fix/clicks/samples.json" --out "$w/robot.yaml" --json
  else
    note "FAIL sv_cli_fixtures: $(tail -n 1 "$logs/cli-fixtures.out")"
    cli_failed=1
  fi
  cli calibrate-lines calibrate-lines --count 4 --json "$w/rec"
  cli samples-harvest samples harvest "$w/rec" --out "$w/set" --quiet
  cli samples-augment samples augment "$w/set"
  cli samples-list samples list "$w/set" --json
  local id
  id=$(grep -Eo '"id": *[0-9]+' "$logs/cli-samples-list.out" | head -n 1 | grep -Eo '[0-9]+$')
  cli samples-preview samples preview "$w/set" "${id:-0}" --out "$w/preview.png"
  cli train-ball train-ball --out "$w/ball.yaml" --weak 4 --stages 2 --quiet --json "$w/set"
  cli detect-trained-ball detect --out "$w/det2.jsonl" --ball-model "$w/ball.yaml" --quiet "$w/rec"
  if [ -d "$real" ]; then
    cli score-real-bitbots score-real --dataset bitbots --config "$root/resources/configs/bitbots_yoeo.yaml" \
      --json "$real/bitbots-yoeo/data/custom"
    cli score-real-msl score-real --dataset msl --config "$root/resources/configs/robocup_ml_msl.yaml" \
      --json "$real/robocup-ml-msl"
  else
    note "skip score-real: no shared real data at $real"
  fi
  return $cli_failed
}

if [ $run_asan = 1 ]; then
  asan=$root/build-asan
  t0=$SECONDS
  if configure "$asan" address,undefined &&
    cmake --build "$asan" -j "$jobs" --target sv_vision_tests sv_calibration_tests sv_app_tests \
      sv_widgets_tests sv_robustness_tests sv_cli_fixtures soccer-vision soccer-vision-cli >"$logs/asan-build.log" 2>&1; then
    note "asan: built in $((SECONDS - t0)) s"
    export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:log_path=$logs/asan"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp:log_path=$logs/asan"
    t0=$SECONDS
    (cd "$asan" && ctest -j "$jobs" --output-on-failure -E 'TranslationsTest' >"$logs/asan-ctest.log" 2>&1) ||
      { note "FAIL asan: tests failed (build-sanitize-logs/asan-ctest.log)"; failed=1; }
    note "asan: tests ran in $((SECONDS - t0)) s, $(grep -Eo '[0-9]+ tests failed out of [0-9]+' "$logs/asan-ctest.log" || echo 'all passed')"
    t0=$SECONDS
    run_cli_commands || failed=1
    note "asan: CLI commands ran in $((SECONDS - t0)) s"
    n=$(reports asan)
    [ "$n" -gt 0 ] && { note "FAIL asan: $n sanitizer report(s): build-sanitize-logs/asan.*"; failed=1; }
    unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
  else
    note "FAIL asan: configure or build failed (build-sanitize-logs/asan-build.log)"
    failed=1
  fi
fi

if [ $run_tsan = 1 ]; then
  tsan=$root/build-tsan
  t0=$SECONDS
  if configure "$tsan" thread &&
    cmake --build "$tsan" -j "$jobs" --target sv_vision_io_tests sv_widgets_tests >"$logs/tsan-build.log" 2>&1; then
    note "tsan: built in $((SECONDS - t0)) s"
    export TSAN_OPTIONS="suppressions=$supp/tsan.supp:second_deadlock_stack=1:log_path=$logs/tsan"
    t0=$SECONDS
    # Only the two suites this tree builds; the others are listed as _NOT_BUILT and skipped.
    (cd "$tsan" && ctest -j "$jobs" --output-on-failure -E 'NOT_BUILT|TranslationsTest' >"$logs/tsan-ctest.log" 2>&1) ||
      { note "FAIL tsan: tests failed (build-sanitize-logs/tsan-ctest.log)"; failed=1; }
    note "tsan: tests ran in $((SECONDS - t0)) s, $(grep -Eo '[0-9]+ tests failed out of [0-9]+' "$logs/tsan-ctest.log" || echo 'all passed')"
    n=$(reports tsan)
    [ "$n" -gt 0 ] && { note "FAIL tsan: $n sanitizer report(s): build-sanitize-logs/tsan.*"; failed=1; }
    unset TSAN_OPTIONS
  else
    note "FAIL tsan: configure or build failed (build-sanitize-logs/tsan-build.log)"
    failed=1
  fi
fi

echo "== sanitize summary ==" >&2
printf '  %s\n' "${summary[@]}" >&2
for f in "$logs"/asan.* "$logs"/tsan.*; do
  [ -s "$f" ] && { echo "== $f" >&2; head -n 40 "$f" >&2; }
done
[ $failed = 0 ] && echo "sanitize: clean" >&2
exit $failed
