#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a result:
#   ./setup.sh demo   install what is missing, build, render the built-in demo into out/demo/
#   ./setup.sh test   install what is missing, build, run the whole test suite
#   ./setup.sh build  install what is missing and build (build/bin/crackfx, build/plugins/)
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
  libopenimageio-dev openimageio-tools libopenexr-dev openexr
  libopencolorio-dev opencolorio-tools libcgal-dev libembree-dev libbullet-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  slurmctld slurmd slurm-client munge  # the render farm tests (tests/farm/) run a Slurm cluster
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

configure_and_build() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" "${launcher[@]}" "$@"
  cmake --build "$BUILD_DIR" -j "$JOBS"
}

case "${1:-}" in
  demo)
    install_missing_packages
    configure_and_build
    "$BUILD_DIR/bin/crackfx" demo --out "$DEMO_OUT"
    ;;
  test)
    install_missing_packages
    configure_and_build -DCRACKFX_BUILD_TESTS=ON
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
    ;;
  build)
    install_missing_packages
    configure_and_build
    ;;
  *)
    sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
