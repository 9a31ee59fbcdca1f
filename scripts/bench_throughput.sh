#!/usr/bin/env bash
# Study throughput per machine for (jobs J, threads per episode T) on the same episodes:
# simulated seconds per wall second for (J, T) = (2, 1), (2, 2) and (1, 2). Each configuration
# runs the given episode configs (two or more: a sweep's episodes/<id>/config.yaml) for
# DURATION simulated seconds; J = 2 runs them two at a time. Records go to OUT/<J>x<T>/<n>;
# thread counts do not change a record, and the script checks that they are byte-identical.
#
#   scripts/bench_throughput.sh FORESIGHT OUT DURATION CONFIG CONFIG [CONFIG...]
#
# Run it on an otherwise idle machine: it measures the machine, not the program alone.
set -euo pipefail
if [ "$#" -lt 5 ]; then
  echo "usage: $0 FORESIGHT OUT DURATION CONFIG CONFIG [CONFIG...]" >&2
  exit 2
fi
foresight=$1
out=$2
duration=$3
shift 3
configs=("$@")
for c in "${configs[@]}"; do
  [ -f "$c" ] || { echo "$0: no config file '$c'" >&2; exit 2; }
done

run_one() {  # J T index
  "$foresight" explore --config "${configs[$3]}" --duration "$duration" --stage-threads "$2" \
    --out "$out/$1x$2/$3" --force > "$out/$1x$2/$3.log" 2>&1
}

measure() {  # J T
  local j=$1 t=$2 i start end
  mkdir -p "$out/${j}x${t}"
  start=$(date +%s.%N)
  for ((i = 0; i < ${#configs[@]}; i += j)); do
    run_one "$j" "$t" "$i" &
    if [ "$j" -ge 2 ] && [ $((i + 1)) -lt ${#configs[@]} ]; then run_one "$j" "$t" $((i + 1)) & fi
    wait
  done
  end=$(date +%s.%N)
  awk -v j="$j" -v t="$t" -v n="${#configs[@]}" -v d="$duration" -v s="$start" -v e="$end" \
    'BEGIN { printf "(J, T) = (%d, %d): %.3f simulated s per wall s (%d episodes x %g s in %.1f s)\n",
             j, t, n * d / (e - s), n, d, e - s }'
}

measure 2 1
measure 2 2
measure 1 2
for ((i = 0; i < ${#configs[@]}; ++i)); do
  for f in summary.json metrics.csv decisions.csv trajectory.csv; do
    for jt in 2x2 1x2; do
      # summary.json names the git revision only; everything else must match byte for byte
      if ! cmp -s "$out/2x1/$i/$f" "$out/$jt/$i/$f"; then
        echo "episode $i: $f differs between (2, 1) and ($jt): threads changed the record" >&2
        exit 1
      fi
    done
  done
done
echo "records identical across (J, T)"
