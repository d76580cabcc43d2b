#!/usr/bin/env bash
# The pipeline's instructions per frame against the bench's floor (cvtColor + Canny + HoughLinesP),
# counted by valgrind's callgrind. Unlike wall time these counts are the same for the same binary
# and frames whatever else the machine is doing, so two builds can be compared on a busy machine.
#   scripts/count_instructions.sh RECORDING [FRAMES (default 20)] [CLI (default build/app/soccer-vision-cli)]
set -euo pipefail
usage="usage: scripts/count_instructions.sh RECORDING [FRAMES] [CLI]"
rec=${1:?$usage}
frames=${2:-20}
cli=${3:-build/app/soccer-vision-cli}
command -v valgrind >/dev/null || { echo "count_instructions: valgrind is not installed (apt-get install valgrind)" >&2; exit 2; }
[ -x "$cli" ] || { echo "count_instructions: $cli: no such program (build first: scripts/build.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" "$cli" bench "$rec" --frames "$frames" --json \
    > "$work/bench.json" 2> "$work/valgrind.log"; then
  grep -v '^==' "$work/valgrind.log" | tail -3 >&2
  exit 2
fi
callgrind_annotate --inclusive=yes --threshold=100 "$work/callgrind.out" > "$work/annotated" 2>/dev/null
count() { grep -m1 "$1" "$work/annotated" | awk '{gsub(",", "", $1); print $1}'; }
pipeline=$(count 'sv::vision::Pipeline::Process(')
floor=$(count 'FloorMs(')
timed=$(grep -o '"frames":[0-9]*' "$work/bench.json" | cut -d: -f2)
[ -n "$pipeline" ] && [ -n "$floor" ] && [ -n "$timed" ] || { echo "count_instructions: no counts for the pipeline or the floor" >&2; exit 2; }
# The bench runs the pipeline twice per frame (a warm-up pass, then the timed one), the floor once.
awk -v p="$pipeline" -v f="$floor" -v n="$timed" 'BEGIN {
  printf "%d frames: pipeline %.1f M instructions per frame, floor %.1f M, pipeline / floor %.2f\n", n, p / 2 / n / 1e6, f / n / 1e6, p / 2 / f }'
