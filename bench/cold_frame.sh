#!/usr/bin/env bash
# The cold frame: a fresh `crackfx render` process rendering frame 72 of the house shot
# (bench/shot.sh: 1920x1080, about 300 pieces, 24 fps; 3 s, two seconds into the fall) without a
# Cache Folder, so the process reads the clips, builds the scene and simulates from the release.
# With two builds it alternates them, A B B A A B..., so that a noisy machine weighs on both alike,
# and prints each run and the medians and ranges of wall time, user and system CPU time and the
# largest resident set; it also checks that both write the same bytes.
#
#   bench/cold_frame.sh [-n ROUNDS] [-f FRAMES] [-s SIZE] [-o OPTION]... CRACKFX [CRACKFX_B]
#
# FRAMES may be a range: `-f 0-120` times the whole shot (README "What it costs"); `-o --passes`
# adds a render option (here: every output into each file); `-s 3840x2160` draws the demo's
# inputs at that size (default 1920x1080). Every frame written is compared.
#
# CRACKFX_PROFILE=1 in the environment adds each run's stages (on stderr, into the run folder).
# BENCH_PREFIX runs each render under a command, e.g. BENCH_PREFIX="chrt -f 10" (as root) to
# keep the renders ahead of other work on a shared machine (a real-time policy also lifts the
# nice 19 of the host's input hashing thread: the figures are a quiet machine's, roughly).
#
# Measured on the 2-core build machine (load 7-14 from other work), 5 rounds A B B A..., A the
# build before the scan-line EXR reader (OpenEXR's line-by-line reader), B with it; medians and
# ranges of two series under BENCH_PREFIX="chrt -f 10": wall 2.79 (2.45-3.60) s -> 2.66
# (2.33-3.62) s and 3.44 (3.13-3.71) s -> 3.37 (3.06-3.77) s, user 4.34 -> 4.11 s and 5.16 ->
# 4.88 s; the five clips decoded by 270 (243-285) ms -> 148 (142-159) ms and 274 (255-299) ms ->
# 150 (148-168) ms into the process, the simulation starting at 395 (348-413) ms -> 281
# (244-288) ms and 388 (357-453) ms -> 286 (279-316) ms. Without chrt, at load 13, the clips
# were decoded by 984 (927-1127) ms -> 584 (526-674) ms. Same bytes in every run.
set -eu
rounds=5
frame=72
extra=()
size=1920x1080
while [ $# -gt 0 ]; do
  case "$1" in
    -n) rounds=$2; shift 2 ;;
    -f) frame=$2; shift 2 ;;
    -o) extra+=("$2"); shift 2 ;;
    -s) size=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] || { echo "usage: $0 [-n ROUNDS] [-f FRAMES] [-s SIZE] [-o OPTION]... CRACKFX [CRACKFX_B]" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
programs=()
for p in "$@"; do programs+=("$(cd "$(dirname "$p")" && pwd)/$(basename "$p")"); done
set -- "${programs[@]}"
work=$(mktemp -d /tmp/cold-frame.XXXXXX)
cd "$work"
# shellcheck source=shot.sh
. "$here/shot.sh"
shot_inputs "$1" "$size" || { echo "the demo inputs could not be drawn with $1" >&2; exit 1; }
builds=$#

run() {  # BUILD-INDEX PROGRAM ROUND
  out="$work/run$1"
  mkdir -p "$out"
  ${BENCH_PREFIX:-} /usr/bin/time -f "%e %U %S %M" -o "$out/time.$3" "$2" render "${SHOT[@]}" ${extra[@]+"${extra[@]}"} --frames "$frame" \
    --out "$out/f.####.exr" --quiet 2>"$out/stderr.$3"
  printf 'build %s round %s: %s s wall, %s s user, %s s sys, %s KB max RSS\n' "$1" "$3" \
    $(tail -n 1 "$out/time.$3")
  tail -n 1 "$out/time.$3" >>"$out/times"
}

# A B, B A, A B...: whichever runs first after a pause meets the machine's fresh memory.
i=1
while [ "$i" -le "$rounds" ]; do
  if [ "$builds" -lt 2 ]; then
    run A "$1" "$i"
  elif [ $((i % 2)) -eq 1 ]; then
    run A "$1" "$i"
    run B "$2" "$i"
  else
    run B "$2" "$i"
    run A "$1" "$i"
  fi
  i=$((i + 1))
done

stat() {  # FILE COLUMN
  awk -v c="$2" '{ print $c }' "$1" | sort -g | awk '{ v[NR] = $1 } END {
    m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
    printf "%s (%s-%s)", m, v[1], v[NR] }'
}
for b in A B; do
  [ -f "$work/run$b/times" ] || continue
  printf '%s: wall %s s, user %s s, sys %s s, max RSS %s KB\n' "$b" \
    "$(stat "$work/run$b/times" 1)" "$(stat "$work/run$b/times" 2)" \
    "$(stat "$work/run$b/times" 3)" "$(stat "$work/run$b/times" 4)"
done
if [ "$builds" -ge 2 ]; then
  differ=0
  for f in "$work"/runA/f.*.exr; do
    cmp -s "$f" "$work/runB/$(basename "$f")" || { echo "$(basename "$f"): the builds' frames differ"; differ=1; }
  done
  [ "$differ" -eq 1 ] || echo "frames $frame: the same bytes"
fi
echo "runs in $work"
