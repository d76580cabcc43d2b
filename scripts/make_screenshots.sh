#!/usr/bin/env bash
# Makes the README's pictures of the workbench (docs/images/gui_*.png) as a user would: the real
# program in a virtual X server, driven with the mouse and keyboard by xdotool, captured by
# ImageMagick's import. Needs xvfb, xdotool and imagemagick (apt-get install xvfb xdotool
# imagemagick) and a built tree (scripts/build.sh).
#   scripts/make_screenshots.sh [OUT_DIR (default docs/images)]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/docs/images}
gui=${SV_BUILD_DIR:-$root/build}/app/gui/soccer-vision
for tool in Xvfb xdotool import; do
  command -v "$tool" >/dev/null || { echo "make_screenshots: $tool is not installed" >&2; exit 2; }
done
[ -x "$gui" ] || { echo "make_screenshots: $gui: build first (scripts/build.sh)" >&2; exit 2; }
real="$root/../shared/data/real"
work=$(mktemp -d)
export DISPLAY=:97 XDG_RUNTIME_DIR="$work/runtime" XDG_CONFIG_HOME="$work/config" XDG_CACHE_HOME="${XDG_CACHE_HOME:-$HOME/.cache}"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
Xvfb "$DISPLAY" -screen 0 1500x900x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
sleep 1

# Starts the GUI with the given arguments and waits for its window; sets $win and $pid.
start() {
  "$gui" "$@" >/dev/null 2>&1 &
  pid=$!
  win=$(xdotool search --sync --onlyvisible --name "Soccer Vision" | head -1)
  xdotool windowmove "$win" 0 0 windowsize "$win" 1500 900
  sleep "${SETTLE:-4}"
}
stop() { kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; }
shot() { import -window "$win" "$1"; echo "make_screenshots: $1" >&2; }
# Clicks at (x, y) in window coordinates, with an optional modifier key held.
click() { xdotool mousemove --window "$win" "$1" "$2"; [ -n "${3:-}" ] && xdotool keydown "$3"; xdotool click 1; [ -n "${3:-}" ] && xdotool keyup "$3"; sleep 0.6; }

# 1. The Pipeline panel on the demo recording, after a few seconds of playing.
start --panel pipeline
sleep 6
xdotool key --window "$win" space
sleep 1
shot "$out/gui_pipeline.png"
stop

# 2. Tuning field green on a real Humanoid League frame (Bit-Bots), paused.
frame="$real/bitbots-yoeo/data/custom/images"
if [ -d "$frame" ]; then
  mkdir -p "$work/one"
  first=$(ls "$frame" | sort | head -1)
  ln -s "$frame/$first" "$work/one/$first"
  SETTLE=5 start "$work/one" --panel colours
  xdotool key --window "$win" space
  sleep 1
  # Grass near the bottom of the image, a stretch of it, then a line marked as not green.
  for xy in "200 700" "420 760" "640 720" "820 780"; do click $xy; done
  xdotool mousemove --window "$win" 300 600 mousedown 1 mousemove --window "$win" 520 660 mouseup 1
  sleep 1
  shot "$out/gui_colours.png"
  stop
else
  echo "make_screenshots: $frame not found; gui_colours.png not made" >&2
fi
