#!/usr/bin/env bash
# The main job: builds what is needed, then runs the demo on a freshly rendered recording.
# Extra arguments go to the program.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh" >&2
exec "${SV_BUILD_DIR:-$root/build}/app/soccer-vision-cli" demo "$@"
