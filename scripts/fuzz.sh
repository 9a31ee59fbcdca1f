#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, clang, ASan+UBSan) and runs each for a bounded time on
# its seed corpus (fuzz/corpus/<format>/, plus the shipped config files for YAML). A crash, an
# uncaught exception, a hang (-timeout), a leak or a run over the memory limit fails the script;
# libFuzzer writes the input that did it into build-fuzz/findings/. Prints each harness's
# executions per second.
#   FORESIGHT_FUZZ_SECONDS  seconds per harness (default 60)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${FORESIGHT_FUZZ_SECONDS:-60}"
build="$root/build-fuzz"
cmake -S "$root/fuzz" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j2
mkdir -p "$build/findings"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
declare -A extra=(
  [yaml]="$root/config $root/config/experiments $root/config/approaches $root/config/regimes $root/config/train"
)
for format in ply labels yaml map_file weight_archive replay_voxels; do
  work="$build/corpus/$format"  # grows here; the committed seeds stay as they are
  mkdir -p "$work"
  seeds=("$root/fuzz/corpus/$format")
  for d in ${extra[$format]:-}; do [ -d "$d" ] && seeds+=("$d"); done
  log="$build/fuzz_$format.log"
  echo "fuzz: $format for ${seconds} s"
  if ! "$build/fuzz_$format" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/findings/${format}_" \
        "$work" "${seeds[@]}" >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz: $format FAILED (input in $build/findings/)" >&2
    exit 1
  fi
  execs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}')
  rate=$(grep -m1 'stat::average_exec_per_sec' "$log" | awk '{print $2}')
  units=$(find "$work" -type f | wc -l)
  echo "fuzz: $format ok: $execs executions, $rate per second, corpus $units inputs"
done
