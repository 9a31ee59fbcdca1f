#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a passing test suite: installs the packages,
# builds (Release), runs every test, then builds again with ASan+UBSan and reruns the unit tests,
# then fuzzes every input file format for a bounded time (scripts/fuzz.sh, clang + libFuzzer).
# FORESIGHT_SKIP_SANITIZERS=1 skips the second build, FORESIGHT_SKIP_FUZZ=1 the fuzzing.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/setup.sh"
# Free disk, in the log: a build that stops on "No space left on device" (stop 36's CI, while
# the session's study sweeps had filled the shared disk) is then read at once.
disk() { echo "test.sh: disk before $1:"; df -h "$root" "${TMPDIR:-/tmp}" | sed 's/^/  /'; }
disk "the Release build"
# ccache (installed by setup.sh) with paths taken relative to the checkout, so a fresh clone in
# another folder reuses what an earlier build on this machine compiled.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build "$root/build" -j2
(cd "$root/build" && ctest --output-on-failure -j2)

if [ "${FORESIGHT_SKIP_SANITIZERS:-0}" != 1 ]; then
  disk "the ASan+UBSan build"
  cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DFORESIGHT_SANITIZE=ON "${launcher[@]}"
  cmake --build "$root/build-asan" -j2
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  (cd "$root/build-asan" && ctest --output-on-failure -L unit -j2)
  # Of the `torch` and `episode` labels, the tests that drive Foresight's own code through the
  # network and the closed loop (weight loading and checks, PALNet's golden forward, UNet2d,
  # dataset labels; one SC-Explorer-gain episode and the crashed/hung sweep): ~4 min here. The
  # rest (training runs, long tours, sweeps of several episodes) would add an estimated 25-30 min
  # under ASan (about 3x their Release time)
  # and exercise the same code again.
  (cd "$root/build-asan" && ctest --output-on-failure -j2 -R \
    'PalnetWeights|Unet2d\.|PalnetTest\.Golden|SscDatasetGeneration|RegressionEpisode\.ConservativeWithTheScxGain|Sweep\.Crashed')
fi

if [ "${FORESIGHT_SKIP_FUZZ:-0}" != 1 ]; then
  disk "fuzzing"
  bash "$root/scripts/fuzz.sh"
fi
