#!/usr/bin/env bash
# The main job: builds what is needed, then starts the GUI on the built-in demo recording (or the
# input given: a recording folder, images, a video, camera:N). Without a display (a headless
# machine, SSH) it runs the CLI demo instead, which prints the paper's Table II for a rendered
# recording. Extra arguments go to the program.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh" >&2
build=${SV_BUILD_DIR:-$root/build}
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] || [ "${QT_QPA_PLATFORM:-}" = offscreen ]; then
  exec "$build/app/gui/soccer-vision" "$@"
fi
echo "start.sh: no display; running the CLI demo instead (build/app/gui/soccer-vision needs one)" >&2
exec "$build/app/soccer-vision-cli" demo "$@"
