#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs the packages, builds, generates the
# default house, renders the camera frame at its start, then runs a default exploration episode
# (the conservative approach with the scene-completion gain and the shipped UNet2d, 15 simulated
# minutes on the default house) and writes its record and snapshots into out/demo/episode.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j2 --target foresight
out="${1:-$root/out/demo}"
cli="$root/build/tools/cli/foresight"
"$cli" scene generate --config "$root/config/default.yaml" --out "$out/scene"
"$cli" render --config "$root/config/default.yaml" --scene "$out/scene" --out "$out"
"$cli" explore --config "$root/config/approaches/conservative_ssc_gain.yaml" --scene "$out/scene" \
  --out "$out/episode" --force
