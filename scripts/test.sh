#!/usr/bin/env bash
# The whole test suite: builds what is needed, then runs every test through ctest.
# Extra arguments go to ctest (e.g. -R Camera).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" --tests
"$root/scripts/build.sh"
cd "${SV_BUILD_DIR:-$root/build}"
exec ctest --output-on-failure -j "${SV_JOBS:-$(nproc)}" "$@"
