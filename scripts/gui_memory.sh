#!/usr/bin/env bash
# The GUI playing a rendered recording in a loop in a virtual X server for a long time, its resident
# memory sampled every few seconds: fails (exit 1) when it grows by more than the bound after the
# warm-up, or when the GUI dies or stops working (its CPU time must keep growing).
#   scripts/gui_memory.sh [--seconds N (600)] [--warmup N (60)] [--every N (10)] [--max-growth-mb MB (2)]
# Needs a built tree (scripts/build.sh) and Xvfb. Report in docs/robustness.md, "Long runs".
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SV_BUILD_DIR:-$root/build}
seconds=600 warmup=60 every=10 bound=2
while [ $# -gt 0 ]; do
  case $1 in
    --seconds) seconds=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --every) every=$2; shift 2 ;;
    --max-growth-mb) bound=$2; shift 2 ;;
    *) echo "gui_memory: unknown argument $1" >&2; exit 2 ;;
  esac
done
gui=$build/app/gui/soccer-vision cli=$build/app/soccer-vision-cli
for f in "$gui" "$cli"; do [ -x "$f" ] || { echo "gui_memory: $f: build first (scripts/build.sh)" >&2; exit 2; }; done
command -v Xvfb >/dev/null || { echo "gui_memory: Xvfb is not installed (apt-get install xvfb)" >&2; exit 2; }

work=$(mktemp -d)
export XDG_RUNTIME_DIR="$work/runtime" XDG_CONFIG_HOME="$work/config" XDG_CACHE_HOME="$work/cache"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
"$cli" synth --out "$work/rec" --frames 40 --seed 7 --variety some >/dev/null
Xvfb -displayfd 3 -screen 0 1400x900x24 3>"$work/display" >/dev/null 2>&1 &
xvfb=$!
gui_pid=
trap '[ -n "$gui_pid" ] && kill "$gui_pid" 2>/dev/null; kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=:$(cat "$work/display")
"$gui" "$work/rec" --lang en >"$work/gui.log" 2>&1 &
gui_pid=$!

rss_mb() { awk '/^VmRSS:/ {printf "%.2f", $2 / 1024}' "/proc/$gui_pid/status"; }
cpu_s() { awk '{printf "%.1f", ($14 + $15) / '"$(getconf CLK_TCK)"'}' "/proc/$gui_pid/stat"; }
alive() { kill -0 "$gui_pid" 2>/dev/null; }

start=$(date +%s) at_warmup= highest= last_cpu=0
echo "gui_memory: ${seconds} s of the GUI looping a 40-frame recording; warm-up ${warmup} s, bound ${bound} MiB"
while :; do
  sleep "$every"
  alive || { echo "gui_memory: the GUI exited; its log:" >&2; cat "$work/gui.log" >&2; exit 1; }
  t=$(( $(date +%s) - start )) rss=$(rss_mb) cpu=$(cpu_s)
  if awk -v a="$cpu" -v b="$last_cpu" 'BEGIN { exit !(a <= b) }'; then
    echo "gui_memory: at ${t} s the GUI used no CPU for ${every} s: it is not playing" >&2; exit 1
  fi
  last_cpu=$cpu
  if [ -z "$at_warmup" ]; then
    echo "  ${t} s: ${rss} MiB (cpu ${cpu} s)"
    if [ "$t" -ge "$warmup" ]; then at_warmup=$rss highest=$rss; echo "  end of warm-up: ${rss} MiB"; fi
  else
    highest=$(awk -v a="$rss" -v b="$highest" 'BEGIN { print (a > b ? a : b) }')
    echo "  ${t} s: ${rss} MiB ($(awk -v a="$rss" -v b="$at_warmup" 'BEGIN { printf "%+.2f", a - b }') MiB, cpu ${cpu} s)"
  fi
  [ "$t" -ge "$seconds" ] && break
done
growth=$(awk -v a="$highest" -v b="$at_warmup" 'BEGIN { printf "%.2f", a - b }')
echo "gui_memory: resident memory after warm-up ${at_warmup} MiB, highest ${highest} MiB: growth ${growth} MiB (bound ${bound}), cpu ${last_cpu} s"
awk -v g="$growth" -v b="$bound" 'BEGIN { exit !(g <= b) }' || { echo "gui_memory: the GUI's memory grew by ${growth} MiB" >&2; exit 1; }
