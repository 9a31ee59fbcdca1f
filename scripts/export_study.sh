#!/usr/bin/env bash
# Copies a sweep folder's small per-episode files (no maps, meshes or trajectories) into a
# results folder that can be committed, re-reported (`foresight report`) and resumed from:
#   bash scripts/export_study.sh SWEEP_DIR RESULTS_DIR
# Finished episodes only (those with summary.json); sweep.json and experiment.yaml as they are.
set -euo pipefail
if [ "$#" -ne 2 ]; then
  echo "usage: $0 SWEEP_DIR RESULTS_DIR" >&2
  exit 2
fi
sweep=$1
out=$2
if [ ! -f "$sweep/sweep.json" ]; then
  echo "$0: $sweep/sweep.json: not a sweep folder" >&2
  exit 2
fi
mkdir -p "$out/episodes"
cp "$sweep/sweep.json" "$sweep/experiment.yaml" "$out/"
for dir in "$sweep"/episodes/*/; do
  [ -f "$dir/summary.json" ] || continue
  id=$(basename "$dir")
  mkdir -p "$out/episodes/$id"
  for f in summary.json metrics.csv timing.json config.yaml decisions.csv collisions.csv; do
    if [ -f "$dir/$f" ]; then cp "$dir/$f" "$out/episodes/$id/$f"; fi
  done
done
