#!/usr/bin/env bash
# Renders every test plate through the plug-in at the effect's defaults and prints the measures
# of tests/art/README.md as two Markdown tables (also written to OUTDIR/measures.md).
#   tests/art/measure.sh BUILD_DIR OUTDIR
# Environment: PLATES (default: every plate of `crackfx_art list`), HEIGHTS (default "512 1024";
# each height followed by its double is also compared), SWEEP (last frame of the crack-phase
# sweep, default 60), REST (frames after rest, default 108,144), COMPARE (frames compared across
# heights, default 4,12,24,108), RENDER=0 (only the tables, from the runs already in OUTDIR).
# Each run is OUTDIR/PLATE/HEIGHT/: art/ (the plate's files) and frames/f.####.exr.
set -euo pipefail
[ $# -eq 2 ] || { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
B=$(cd "$1" && pwd)
OUT=$2
ART="$B/bin/crackfx_art" MEASURE="$B/bin/crackfx_art_measure" CRACKFX="$B/bin/crackfx"
for tool in "$ART" "$MEASURE" "$CRACKFX"; do
  [ -x "$tool" ] || { echo "measure.sh: $tool is missing: build with -DCRACKFX_BUILD_TESTS=ON" >&2; exit 1; }
done
PLATES=${PLATES:-$("$ART" list | cut -d' ' -f1 | tr '\n' ' ')}
HEIGHTS=${HEIGHTS:-512 1024}
SWEEP=${SWEEP:-60}
REST=${REST:-108,144}
COMPARE=${COMPARE:-4,12,24,108}
mkdir -p "$OUT"

RENDER=${RENDER:-1}
STEP=12  # sweep frames rendered at a time, until the pieces move

# Frames FIRST..LAST not in the comma-separated SKIP, comma-separated.
frames_between() {
  local list=() f
  for ((f = $1; f <= $2; f++)); do
    case ",$3," in *",$f,"*) ;; *) list+=("$f") ;; esac
  done
  (IFS=,; echo "${list[*]}")
}

# One plate at one height: its art; every output at frame 0 (the cells at rest), the compared
# frames and the rest frames; then Beauty and Motion over the sweep, a few frames at a time
# until the first frame in which the pieces move.
render_run() {
  local plate=$1 height=$2 run="$OUT/$1/$2"
  rm -rf "$run"
  mkdir -p "$run/frames"
  "$ART" write "$plate" --height "$height" --out "$run/art"
  local clips=(--clip Source="$run/art/plate.exr" --clip FrontMatte="$run/art/fh.exr"
               --clip BackMatte="$run/art/bh.exr")
  [ -f "$run/art/shadow.exr" ] && clips+=(--clip ShadowMatte="$run/art/shadow.exr")
  local full
  full=$(echo "0,$REST,$COMPARE" | tr ',' '\n' | sort -nu | paste -sd,)
  "$CRACKFX" render "${clips[@]}" --fps 24 --frames "$full" --passes --out "$run/frames/f.####.exr" --quiet
  local last=0 next list moving
  while [ "$last" -lt "$SWEEP" ]; do
    next=$((last + STEP < SWEEP ? last + STEP : SWEEP))
    list=$(frames_between $((last + 1)) "$next" "$full")
    [ -n "$list" ] && "$CRACKFX" render "${clips[@]}" --fps 24 --frames "$list" \
      --passes output=Beauty,Motion --out "$run/frames/f.####.exr" --quiet
    last=$next
    moving=$("$MEASURE" phase "$run" --sweep "0-$last")
    if [ "${moving#* }" != "-1" ]; then break; fi  # (a plate whose pieces never move goes on)
  done
}

if [ "$RENDER" != 0 ]; then
  for plate in $PLATES; do
    for height in $HEIGHTS; do
      echo "measure.sh: $plate at $height lines" >&2
      render_run "$plate" "$height"
    done
  done
fi

{
  echo "Hole share and crack phase (defaults, 24 fps, no Background clip):"
  echo
  header=--header
  for plate in $PLATES; do
    for height in $HEIGHTS; do
      "$MEASURE" run "$OUT/$plate/$height" --sweep "0-$SWEEP" --rest "$REST" --label "$plate" $header
      header=
    done
  done
  for small in $HEIGHTS; do
    large=$((small * 2))
    case " $HEIGHTS " in *" $large "*) ;; *) continue ;; esac
    echo
    echo "The same art at $small and $large lines ($large box-downsized by 2):"
    echo
    header=--header
    for plate in $PLATES; do
      "$MEASURE" compare "$OUT/$plate/$small" "$OUT/$plate/$large" --sweep "0-$SWEEP" \
        --frames "$COMPARE" --cells 0 --pile "${REST%%,*}" --label "$plate" $header
      header=
    done
  done
} | tee "$OUT/measures.md"
