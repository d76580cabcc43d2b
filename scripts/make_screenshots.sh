#!/usr/bin/env bash
# Makes the README's pictures of the workbench (docs/images/gui_*.png) as a user would: the real
# program in a virtual X server, driven with the mouse and keyboard by xdotool, captured by
# ImageMagick's import. Needs xvfb, xdotool and imagemagick (apt-get install xvfb xdotool
# imagemagick) and a built tree (scripts/build.sh).
#   scripts/make_screenshots.sh [OUT_DIR (default docs/images)]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/docs/images}
mkdir -p "$out"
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

# 3. A parameter changed (bold, with its stage's count) and its effect on the paused frame.
printf 'field_lines:\n   min_v_g: 16\n' > "$work/tuned.yaml"
start --panel parameters --config "$work/tuned.yaml"
xdotool key --window "$win" space
sleep 1
# The filter (top of the panel) narrowed to the changed parameter.
click 1140 72
xdotool type --delay 60 "min_v_g"
sleep 1
shot "$out/gui_parameters.png"
stop

# 4. The Samples panel over a sample set harvested from the demo recording (the panel reopens the
#    last set it had, from the settings).
demo="$XDG_CACHE_HOME/soccer-vision/soccer-vision/default-recording-v1"
cli=${SV_BUILD_DIR:-$root/build}/app/soccer-vision-cli
if [ -d "$demo" ]; then
  "$cli" samples harvest "$demo" --out "$work/set" --every 4 --quiet >/dev/null
  "$cli" samples augment "$work/set" >/dev/null
  mkdir -p "$XDG_CONFIG_HOME/soccer-vision"
  printf '[samples]\nfolder=%s\n' "$work/set" > "$XDG_CONFIG_HOME/soccer-vision/soccer-vision.conf"
fi
start --panel samples
xdotool key --window "$win" space
sleep 1
shot "$out/gui_samples.png"
stop

# 5. The Kinematics panel after "From field lines": a recording rendered with a robot whose
#    torso-camera offset is off by about 2 cm and 2 deg, opened with zero offsets; the field's lines
#    drawn with the start offsets (red) and with the solved ones (light blue). The button is found
#    by scrolling the panel to its end (window coordinates of this 1500x900 layout).
printf 'offset_translation_m: [0.02, -0.015, 0.01]\noffset_rotation_rad: [0.02, -0.035, 0.025]\n' > "$work/true_robot.yaml"
"$cli" synth --out "$work/offset" --frames 24 --seed 3 --lighting normal --robot "$work/true_robot.yaml" >/dev/null
sed -i 's/^offset_translation_m: .*/offset_translation_m: [0, 0, 0]/; s/^offset_rotation_rad: .*/offset_rotation_rad: [0, 0, 0]/' "$work/offset/robot.yaml"
start "$work/offset" --panel kinematics
xdotool key --window "$win" space
xdotool mousemove --window "$win" 1200 600
for _ in $(seq 1 15); do xdotool click 5; done
sleep 1
click 1222 683
sleep 8
shot "$out/gui_kinematics.png"
stop

# 6. The Intrinsics panel on OpenCV's own chessboard views (Debian's opencv-doc), the board found.
lefts=/usr/share/doc/opencv-doc/examples/data
if ls "$lefts"/left0*.jpg >/dev/null 2>&1; then
  mkdir -p "$work/lefts"
  cp "$lefts"/left*.jpg "$work/lefts/"
  start "$work/lefts" --panel intrinsics
  xdotool key --window "$win" space
  sleep 2
  shot "$out/gui_intrinsics.png"
  stop
else
  echo "make_screenshots: $lefts/left*.jpg not found (apt-get install opencv-doc); gui_intrinsics.png not made" >&2
fi
