#!/bin/sh
# What ./setup.sh runs for each of its commands, with cmake, ctest, dpkg-query and the built
# crackfx replaced by stand-ins that log their arguments: demo and build compile only the
# program and the plug-in (no test, no benchmark), test configures and builds everything and
# runs ctest (FUZZ_SECONDS=0: without the libFuzzer runs, which build with clang). Usage: check_setup.sh SOURCE_DIR SCRATCH_DIR
set -eu
src=$1
work=$2
rm -rf "$work"
mkdir -p "$work/bin" "$work/build/bin"
log="$work/log"
for tool in cmake ctest; do
  printf '#!/bin/sh\necho "%s $*" >> "%s"\n' "$tool" "$log" > "$work/bin/$tool"
done
printf '#!/bin/sh\necho "crackfx $*" >> "%s"\n' "$log" > "$work/build/bin/crackfx"
printf '#!/bin/sh\necho "install ok installed"\n' > "$work/bin/dpkg-query"
chmod +x "$work/bin/"* "$work/build/bin/crackfx"

fail() {
  echo "setup.sh $command: $1; it ran:" >&2
  cat "$log" >&2
  exit 1
}

for command in build demo test; do
  : > "$log"
  PATH="$work/bin:$PATH" FUZZ_SECONDS=0 BUILD_DIR="$work/build" DEMO_OUT="$work/demo" JOBS=2 \
    "$src/setup.sh" "$command" > "$work/out" 2>&1 || fail "exited non-zero"
  builds=$(grep -c '^cmake --build' "$log" || true)
  [ "$builds" -eq 1 ] || fail "$builds builds instead of one"
  case $command in
    build | demo)
      grep -q '^cmake --build .* --target crackfx CrackFX$' "$log" ||
        fail "the build is not of the program and the plug-in alone"
      ! grep -q 'CRACKFX_BUILD_TESTS=ON\|CRACKFX_BUILD_BENCHMARKS=ON\|^ctest' "$log" ||
        fail "tests or benchmarks asked for"
      ;;
    test)
      grep -q '^cmake -S .*-DCRACKFX_BUILD_TESTS=ON -DCRACKFX_BUILD_BENCHMARKS=ON' "$log" ||
        fail "tests and benchmarks not configured"
      ! grep -q -- '--target' "$log" || fail "only some targets built"
      grep -q '^ctest ' "$log" || fail "no ctest"
      ;;
  esac
  if [ "$command" = demo ]; then
    grep -q "^crackfx demo --out $work/demo$" "$log" || fail "no demo rendered"
  fi
  echo "setup.sh $command: $(tr '\n' ';' < "$log")"
done
rm -rf "$work"
