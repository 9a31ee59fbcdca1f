#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs the packages, builds, generates the
# default house, renders the camera frame at its start and a top-down snapshot, and builds the
# measured map along a camera loop, into out/demo. (The full exploration episode replaces these
# steps once the closed loop exists.)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j2 --target foresight
out="${1:-$root/out/demo}"
"$root/build/tools/cli/foresight" scene generate --config "$root/config/default.yaml" --out "$out/scene"
"$root/build/tools/cli/foresight" render --config "$root/config/default.yaml" --scene "$out/scene" --out "$out"
"$root/build/tools/cli/foresight" map build --config "$root/config/default.yaml" --scene "$out/scene" --frames 100 --out "$out/map"
