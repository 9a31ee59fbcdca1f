#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs the packages, builds, generates the
# default house and renders the camera frame at its start and a top-down snapshot into out/demo.
# (The full exploration episode replaces the render step once the closed loop exists.)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j2 --target foresight
out="${1:-$root/out/demo}"
"$root/build/tools/cli/foresight" scene generate --config "$root/config/default.yaml" --out "$out/scene"
"$root/build/tools/cli/foresight" render --config "$root/config/default.yaml" --scene "$out/scene" --out "$out"
