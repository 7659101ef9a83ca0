#!/usr/bin/env bash
# A small shot submitted with `crackfx farm slurm` to a one-node Slurm cluster of its own: one
# bake job, then an array of chunks, two at a time; every frame is bit-identical to a local
# render, the bake's log says what it wrote, and a rerun finds nothing to submit.
#   test_farm_shot.sh CRACKFX
CRACKFX=$1
source "$(dirname "$0")/farm_test_lib.sh"
cluster_start || exit 1
make_shot 320x180

farm=("$CRACKFX" farm slurm --chunk 4 --max-running 2 --cache cache --logs logs --wait --
  render "${SHOT[@]}" --frames 20-33 --out farm/h.####.exr)
out=$("${farm[@]}" 2>&1) || fail "farm slurm failed: $out"
echo "$out"
grep -q "submitted bake job [0-9]* and chunk array [0-9]* (4 of 4 chunks, 14 frames missing of 14)" <<<"$out" ||
  fail "farm slurm did not say what it submitted"
grep -q "all 14 frames are finished" <<<"$out" || fail "farm slurm --wait did not check the frames"
grep -q "Bake Simulation: wrote .*cache/crackfx-sim-.*\.bin, the fall of [0-9]* pieces" logs/*-bake-*.log ||
  fail "the bake's log does not say what it wrote: $(cat logs/*-bake-*.log)"
for log in logs/crackfx-h-*_*.log; do
  grep -q "crackfx farm: chunk [0-3], frames " "$log" || fail "$log does not name its frames"
done
[ "$(ls cache)" = "$(cd cache && ls crackfx-sim-*.bin)" ] || fail "the cache holds more than the simulation"
same_frames_as_local 20-33

again=$("${farm[@]}" 2>&1) || fail "the rerun failed: $again"
grep -q "all 14 frames of farm/h.####.exr are finished: nothing to submit" <<<"$again" ||
  fail "the rerun submitted again: $again"
echo PASS
