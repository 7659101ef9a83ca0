#!/usr/bin/env bash
# crackfx against Blender doing the same job, timed side by side in one sitting: a 1920x1080
# shot of FRAMES frames and about 300 pieces. Rounds alternate the two so that both see the
# same load; the figures are wall-clock seconds of the whole job, and their medians.
#   bench/blender/compare.sh build/bin/crackfx [ROUNDS (default 3)] [FRAMES (default 121)]
# crackfx: `crackfx render` of the house demo's inputs with 170 + 130 cells (fracture,
# simulation, render and EXR writes in one process; the demo inputs are drawn first, untimed).
# Blender: shot.py, Cell Fracture of a slab into 300 pieces + rigid-body bake + Workbench render
# with shadows to EXR, in one background Blender (its start-up included).
# Needs: apt-get install blender xvfb xauth libgl1-mesa-dri (Workbench needs an OpenGL context:
# xvfb-run gives it Mesa's software one). Use a quiet machine: the ratio is what it is for.
set -u
CRACKFX=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
ROUNDS=${2:-3}
FRAMES=${3:-121}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../shot.sh"
command -v blender >/dev/null && command -v xvfb-run >/dev/null || {
  echo "compare.sh: needs blender and xvfb-run: apt-get install blender xvfb xauth libgl1-mesa-dri" >&2
  exit 2
}
WORK=$(mktemp -d /tmp/crackfx-blender.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
shot_inputs "$CRACKFX" || exit 1
for round in $(seq "$ROUNDS"); do
  rm -rf c && mkdir c
  t0=$(now)
  "$CRACKFX" render "${SHOT[@]}" --frames 0-$((FRAMES - 1)) --out c/h.####.exr --quiet || exit 1
  t1=$(now)
  calc "$t1 - $t0" >>crackfx.times; echo >>crackfx.times
  rm -rf b && mkdir b
  t0=$(now)
  xvfb-run -a -s "-screen 0 1920x1080x24" blender -b --factory-startup -noaudio \
    -P "$here/shot.py" -- "$WORK/b" 300 "$FRAMES" 1920 1080 >blender.log 2>&1 || {
    tail -20 blender.log >&2
    exit 1
  }
  t1=$(now)
  calc "$t1 - $t0" >>blender.times; echo >>blender.times
  [ "$(ls b | wc -l)" -eq "$FRAMES" ] || { echo "Blender wrote $(ls b | wc -l) frames" >&2; exit 1; }
  echo "round $round: crackfx $(tail -1 crackfx.times) s, Blender $(tail -1 blender.times) s" \
    "($(grep -E '^(stage|pieces)' blender.log | tr '\n' ' '))"
done
c=$(median <crackfx.times)
b=$(median <blender.times)
echo "median: crackfx $c s, Blender Workbench $b s, ratio $(calc "$b / $c")x"
