#!/usr/bin/env bash
# A chunk's render is killed mid-chunk (SIGKILL, as a preempted or dead node's task): its log says
# which frames failed and why, and rerunning the same `crackfx farm slurm` command submits that
# chunk alone, which resumes it and finishes the shot; every frame is then bit-identical to a
# local render and nothing but frames is left beside them.
#   test_farm_kill.sh CRACKFX
CRACKFX=$1
source "$(dirname "$0")/farm_test_lib.sh"
cluster_start || exit 1
make_shot 640x360

# The documented command; farm options given to it come before the render's.
submit() {
  "$CRACKFX" farm slurm --chunk 6 --max-running 2 --cache cache --logs logs "$@" -- \
    render "${SHOT[@]}" --frames 30-47 --out farm/h.####.exr
}
out=$(submit 2>&1) || fail "farm slurm failed: $out"
echo "$out"
array=$(sed -n 's/.*and chunk array \([0-9]*\).*/\1/p' <<<"$out")
[ -n "$array" ] || fail "no array job id in: $out"

# Chunk 1 renders frames 36-41: once its first frame is written, its crackfx is killed.
victim=""
deadline=$((SECONDS + 60))
until [ -n "$victim" ]; do
  [ $SECONDS -lt $deadline ] || fail "chunk 1 did not start rendering within 60 s"
  if [ -f farm/h.0036.exr ]; then
    [ -f farm/h.0041.exr ] && fail "chunk 1 finished before it could be killed"
    task=$(squeue -h -j "${array}_1" -o %A 2>/dev/null)
    for pid in $(scontrol listpids "$task" "$CLUSTER_NODE" 2>/dev/null | awk 'NR > 1 { print $1 }'); do
      [ "$(cat /proc/$pid/comm 2>/dev/null)" = crackfx ] && victim=$pid
    done
  fi
  sleep 0.05
done
kill -KILL "$victim"
echo "killed crackfx $victim of task ${array}_1"
array_ended() { [ -z "$(squeue -h -j "$array" -o %i 2>/dev/null)" ]; }
cluster_wait_for 120 array_ended ||
  fail "the array did not end within 120 s: $(squeue -r --states=all; tail -n 3 logs/*.log)"
log=logs/crackfx-h-${array}_1.log
grep -q "crackfx farm: chunk 1, frames 36-41: FAILED (killed by signal 9)" "$log" ||
  fail "the killed chunk's log does not say which frames failed and why: $(cat "$log")"
[ -f farm/h.0041.exr ] && fail "the killed chunk wrote its last frame"

again=$(submit --wait 2>&1) || fail "the rerun failed: $again"
echo "$again"
grep -q "(1 of 3 chunks, [0-9]* frames missing of 18)" <<<"$again" ||
  fail "the rerun did not submit the killed chunk alone"
grep -q "all 18 frames are finished" <<<"$again" || fail "the rerun did not finish the shot"
grep -q "already finished" logs/crackfx-h-*_1.log || fail "the rerun chunk did not resume"
leftovers=$(ls -A farm | grep -v '^h\.[0-9]*\.exr$' | grep -v '^farm-logs$' || true)
[ -z "$leftovers" ] || fail "files other than frames are left in farm/: $leftovers"
same_frames_as_local 30-47
echo PASS
