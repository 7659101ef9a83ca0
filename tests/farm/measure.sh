#!/usr/bin/env bash
# The farm path against one local render, on a one-node Slurm cluster of its own (cluster.sh):
# a 1920x1080 shot of about 300 pieces (the house demo's inputs with more cells), frames 0-120,
# chunks of 10 frames, 2 tasks at once. Rounds alternate local and farm so that both see the same
# load; the figures are medians.
#   tests/farm/measure.sh build/bin/crackfx [ROUNDS (default 3)]
# Needs root and the Slurm and MUNGE packages, as the farm tests. Prints, per round and as medians:
#   local  one `crackfx render --frames 0-120` (it simulates once, in memory)
#   farm   `crackfx farm slurm` from submit to the last frame written (its shot check, the bake
#          job, 13 chunk jobs, each a crackfx process that reads the clips and the baked run)
# and where the farm's extra time goes: the bake job, the chunks' own run time beyond the local
# render's (13 processes each starting, reading clips and building the scene) and what is left
# (scheduling: job starts, the dependency, queue gaps).
set -u
CRACKFX=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
ROUNDS=${2:-3}
FRAMES=0-120
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../bench/shot.sh"
source "$here/cluster.sh"

WORK=$(mktemp -d /tmp/crackfx-farm-measure.XXXXXX)
finish() {
  local status=$?
  cluster_stop
  rm -rf "$WORK"
  exit $status
}
trap finish EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
cluster_start || exit 1
cd "$WORK"

shot_inputs "$CRACKFX" || exit 1

load() { cut -d' ' -f1 /proc/loadavg; }
# The latest modification time among the frames in folder $1, in seconds.
last_frame() { stat -c %.9Y "$1"/h.*.exr | sort -g | tail -1; }

for round in $(seq "$ROUNDS"); do
  rm -rf local && mkdir local
  l0=$(load)
  t0=$(now)
  "$CRACKFX" render "${SHOT[@]}" --frames $FRAMES --out local/h.####.exr --quiet || exit 1
  t1=$(now)
  calc "$t1 - $t0" >>local.times; echo >>local.times
  echo "round $round local: $(tail -1 local.times) s (load $l0 -> $(load))"

  rm -rf farm cache logs && mkdir farm
  l0=$(load)
  t0=$(now)
  "$CRACKFX" farm slurm --chunk 10 --max-running 2 --cache cache --logs logs --wait --quiet -- \
    render "${SHOT[@]}" --frames $FRAMES --out farm/h.####.exr || exit 1
  calc "$(last_frame farm) - $t0" >>farm.times; echo >>farm.times
  bake=$(sed -n 's/.*baked in \([0-9.]*\) s.*/\1/p' logs/*-bake-*.log)
  pieces=$(sed -n 's/.*the fall of \([0-9]*\) pieces.*/\1/p' logs/*-bake-*.log)
  chunks=$(cat logs/crackfx-h-*_*.log | sed -n 's/.*wrote [0-9]* frames* to .* in \([0-9.]*\) s.*/\1/p' |
    awk '{ s += $1 } END { print s }')
  echo "$bake" >>bake.times
  echo "$chunks" >>chunks.times
  echo "round $round farm: $(tail -1 farm.times) s to the last frame (load $l0 -> $(load));" \
    "bake job $bake s ($pieces pieces), the 13 chunks' crackfx $chunks s in all"
done

L=$(median <local.times)
F=$(median <farm.times)
B=$(median <bake.times)
S=$(median <chunks.times)
echo
echo "medians of $ROUNDS rounds, 121 frames at 1920x1080, chunks of 10, 2 at a time, $(nproc) CPUs:"
echo "  local render        $L s"
echo "  farm, submit->last  $F s"
echo "  ratio farm / local  $(awk "BEGIN { printf \"%.3f\", $F / $L }")"
echo "where the farm's extra $(calc "$F - $L") s go:"
echo "  bake job (runs before any chunk)               $B s"
echo "  the chunks' run time / 2, beyond the local one $(calc "$S / 2 - $L") s" \
  "(13 processes on 1 CPU each, 2 at a time: start-up, clips, scene)"
echo "  the rest: scheduling, dependency, queue gaps   $(calc "$F - $B - $S / 2") s"
