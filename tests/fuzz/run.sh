#!/usr/bin/env bash
# Builds the fuzz targets with clang, libFuzzer, ASan and UBSan (in build-fuzz/) and runs each
# over its corpus for a while:
#   tests/fuzz/run.sh                      every target for 10 seconds
#   tests/fuzz/run.sh --seconds 1800 json  one target for half an hour
#   tests/fuzz/run.sh --replay             every target once over its committed corpus (the
#                                          seeds and every crash input found): the same runs
#                                          each time, as ./setup.sh test does
#   tests/fuzz/run.sh --list               the targets
# Environment: FUZZ_BUILD_DIR (default build-fuzz), JOBS (build jobs, default all cores),
# FUZZ_NICE (default 19: fuzzing yields to everything else on the machine).
# New inputs go to FUZZ_BUILD_DIR/corpus/NAME (seeded from tests/fuzz/corpus/NAME), findings to
# FUZZ_BUILD_DIR/findings/NAME/; each target's executions and coverage are printed. Exit status
# 1 when a target found a crash, a leak, a timeout or a broken promise.
set -euo pipefail
cd "$(dirname "$0")/../.."

BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz}
JOBS=${JOBS:-$(nproc)}
NICE=${FUZZ_NICE:-19}
SECONDS_EACH=10
REPLAY=0
TARGETS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) SECONDS_EACH=$2; shift 2 ;;
    --replay) REPLAY=1; shift ;;
    --list) sed -n 's/^crackfx_add_fuzzer(\([a-z_]*\).*/\1/p' tests/fuzz/CMakeLists.txt; exit 0 ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "run.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) TARGETS+=("$1"); shift ;;
  esac
done
[ ${#TARGETS[@]} -eq 0 ] && mapfile -t TARGETS < <("$0" --list)

if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
    -DCRACKFX_BUILD_FUZZERS=ON -DCRACKFX_BUILD_TESTS=OFF -DCRACKFX_BUILD_BENCHMARKS=OFF \
    -DCRACKFX_WERROR=OFF >/dev/null
fi
cmake --build "$BUILD_DIR" -j "$JOBS" --target fuzzers

# Leaks inside the libraries we call (OpenImageIO's and OpenEXR's caches) are theirs.
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=0
for name in "${TARGETS[@]}"; do
  program="$BUILD_DIR/fuzz/fuzz_$name"
  [ -x "$program" ] || { echo "run.sh: no fuzz target '$name' (see --list)" >&2; exit 2; }
  corpus="$BUILD_DIR/corpus/$name" findings="$BUILD_DIR/findings/$name"
  mkdir -p "$corpus" "$findings"
  log="$findings/last-run.log"
  options=()
  # libpng's error path inside OpenImageIO longjmps past strings it allocated: their leak, with
  # stacks too short to suppress by name (our leaks are the load test's and sanitize's to find).
  asan=${ASAN_OPTIONS:-}
  if [ "$name" = image_read ]; then
    options+=(-detect_leaks=0)
    asan=detect_leaks=0
  fi
  if [ $REPLAY = 1 ]; then
    options+=(-runs=0 "tests/fuzz/corpus/$name")
  else
    options+=(-max_total_time="$SECONDS_EACH" "$corpus" "tests/fuzz/corpus/$name")
  fi
  set +e
  ASAN_OPTIONS=$asan nice -n "$NICE" "$program" -timeout=60 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$findings/" "${options[@]}" >"$log" 2>&1
  status=$?
  set -e
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  coverage=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1)
  if [ $status -eq 0 ]; then
    if [ $REPLAY = 1 ]; then
      echo "fuzz $name: ok, its corpus replayed ($coverage)"
    else
      echo "fuzz $name: ok, ${runs:-0} runs in ${SECONDS_EACH}s, $coverage"
    fi
  else
    failed=1
    echo "fuzz $name: FAILED after ${runs:-?} runs ($log):"
    grep -E 'ERROR|broken promise|SUMMARY|Test unit written' "$log" | head -5 | sed 's/^/  /'
  fi
done
exit $failed
