#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh), configures once and builds everything in build/
# (Release, Ninja, ccache when present). Safe to run again: only what changed is rebuilt.
# Environment: SV_BUILD_DIR (default build), SV_JOBS (default: all cores), SV_CMAKE_ARGS (extra).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
build=${SV_BUILD_DIR:-$root/build}
jobs=${SV_JOBS:-$(nproc)}
if [ ! -f "$build/build.ninja" ]; then
  # shellcheck disable=SC2086
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release ${SV_CMAKE_ARGS:-} >/dev/null
fi
cmake --build "$build" -j "$jobs"
