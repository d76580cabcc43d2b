#!/usr/bin/env bash
# Installs every Debian 12 package the build, the tests and the GUI need. Idempotent: packages
# already present are not reinstalled and apt-get update runs only when something is missing.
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
