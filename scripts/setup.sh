#!/usr/bin/env bash
# Installs every Debian 12 package the build, the tests and the GUI need (--tests: also the test
# references below). Idempotent: packages already present are not reinstalled and apt-get update
# runs only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libopencv-dev libceres-dev libeigen3-dev
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev libxkbcommon-dev
  qt6-tools-dev qt6-l10n-tools qt6-tools-dev-tools
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth
  clang        # scripts/fuzz.sh: libFuzzer
  opencv-doc   # OpenCV's sample chessboard views (left*.jpg): the intrinsics reference test
)
# With --tests (scripts/test.sh) also the references that only tests use, kept off a plain start.
if [ "${1:-}" = "--tests" ]; then
  # mrcal, the projection uncertainty's reference (tests/app/uncertainty_mrcal_test.cpp); gnuplot-nox
  # satisfies its plotting library's gnuplot without pulling in a desktop toolkit.
  packages+=(python3-mrcal gnuplot-nox)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
