#!/usr/bin/env bash
# Installs every Debian 12 package Foresight needs (all modules, tests and benchmarks).
# Idempotent: packages already present are left alone. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  libeigen3-dev
  libbullet-dev
  libembree-dev libtbb-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libosmesa6-dev
  libtorch-dev libopenblas0-openmp zlib1g-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libfmt-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libassimp-dev
  libopen3d-dev liboctomap-dev
  gnuplot-nox
  clang libclang-rt-14-dev
  slurm-wlm munge
  chromium libjs-three
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
