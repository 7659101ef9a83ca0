#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a result:
#   ./setup.sh demo   install what is missing, build, render the built-in demo into out/demo/
#   ./setup.sh test   install what is missing, build, run the whole test suite, then build the
#                     fuzz targets with clang (build-fuzz/) and run each over its corpus
#   ./setup.sh build  install what is missing and build (build/bin/crackfx, build/plugins/)
#   ./setup.sh fuzz [SECONDS] [TARGET...]  runs the fuzz targets for as long as asked (default
#                     600 s each; tests/fuzz/run.sh --list names them)
#   ./setup.sh sanitize  the whole test suite built with ASan, UBSan and LeakSanitizer, in
#                     build-asan/ (the load test asks LeakSanitizer after its thousand instance
#                     cycles too); prints how long the build and the suite took
# demo and build compile the program and the plug-in only; test also the tests and benchmarks.
# Environment: BUILD_DIR (default build), BUILD_TYPE (default Release), JOBS (default: all cores),
# DEMO_OUT (default out/demo).
set -euo pipefail
cd "$(dirname "$0")"

BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}
JOBS=${JOBS:-$(nproc)}
DEMO_OUT=${DEMO_OUT:-out/demo}

# Debian 12 packages: compilers, CMake, and the libraries of docs/dependencies (see README).
PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache
  libopenimageio-dev openimageio-tools libopenexr-dev openexr zlib1g-dev
  libopencolorio-dev opencolorio-tools libcgal-dev libembree-dev libbullet-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev
  clang libfuzzer-14-dev libclang-rt-14-dev
  slurmctld slurmd slurm-client munge  # the render farm tests (tests/farm/) run a Slurm cluster
  python3  # tests/cli/user_mistakes.sh writes its broken PNG and EXR files with it
)

install_missing_packages() {
  local missing=()
  for pkg in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

configure() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" "${launcher[@]}" "$@"
}

# The program (with its image module) and the plug-in: what the demo and an install need.
build_product() {
  configure
  cmake --build "$BUILD_DIR" -j "$JOBS" --target crackfx CrackFX
}

case "${1:-}" in
  demo)
    install_missing_packages
    build_product
    "$BUILD_DIR/bin/crackfx" demo --out "$DEMO_OUT"
    ;;
  test)
    install_missing_packages
    configure -DCRACKFX_BUILD_TESTS=ON -DCRACKFX_BUILD_BENCHMARKS=ON
    cmake --build "$BUILD_DIR" -j "$JOBS"
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
    # Every fuzz target over its committed corpus under ASan and UBSan (the same inputs each
    # run); FUZZ_SECONDS=N fuzzes each for N seconds instead, FUZZ_SECONDS=0 leaves them out.
    case "${FUZZ_SECONDS:-replay}" in
      0) ;;
      replay) JOBS="$JOBS" FUZZ_NICE=0 tests/fuzz/run.sh --replay ;;
      *) JOBS="$JOBS" FUZZ_NICE=0 tests/fuzz/run.sh --seconds "$FUZZ_SECONDS" ;;
    esac
    ;;
  fuzz)
    install_missing_packages
    shift
    seconds=600
    if [[ "${1:-}" =~ ^[0-9]+$ ]]; then seconds=$1; shift; fi
    JOBS="$JOBS" tests/fuzz/run.sh --seconds "$seconds" "$@"
    ;;
  sanitize)
    install_missing_packages
    BUILD_DIR=${SANITIZE_BUILD_DIR:-build-asan}
    configure -DCRACKFX_BUILD_TESTS=ON -DCRACKFX_SANITIZE=ON -DCRACKFX_BUILD_BENCHMARKS=OFF
    started=$SECONDS
    cmake --build "$BUILD_DIR" -j "$JOBS"
    built=$SECONDS
    # Leaks inside the libraries we call are theirs (tests/fuzz/lsan.supp says which).
    status=0
    ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}" \
      LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0" \
      UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
      ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" || status=$?
    echo "sanitize: build $((built - started)) s, suite $((SECONDS - built)) s"
    exit $status
    ;;
  build)
    install_missing_packages
    build_product
    ;;
  *)
    sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
