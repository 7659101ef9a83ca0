#!/usr/bin/env bash
# Renders every test plate through the plug-in at the effect's defaults and prints the measures
# of tests/art/README.md as two Markdown tables (also written to OUTDIR/measures.md).
#   tests/art/measure.sh BUILD_DIR OUTDIR
# Environment: PLATES (default: every plate of `crackfx_art list`), HEIGHTS (default "512 1024";
# each height followed by its double is also compared), SWEEP (last frame of the crack-phase
# sweep, default 60), REST (frames after rest, default 108,144), COMPARE (frames compared across
# heights, default 4,12,24,108).
# Each run is OUTDIR/PLATE/HEIGHT/: art/ (the plate's files) and frames/f.####.exr.
set -euo pipefail
[ $# -eq 2 ] || { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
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

# One plate at one height: its art, the sweep (Beauty and Motion), and every output at frame 0
# (the cells at rest), the compared frames past the sweep and the rest frames.
render_run() {
  local plate=$1 height=$2 run="$OUT/$1/$2"
  rm -rf "$run"
  mkdir -p "$run/frames"
  "$ART" write "$plate" --height "$height" --out "$run/art"
  local clips=(--clip Source="$run/art/plate.exr" --clip FrontMatte="$run/art/fh.exr"
               --clip BackMatte="$run/art/bh.exr")
  [ -f "$run/art/shadow.exr" ] && clips+=(--clip ShadowMatte="$run/art/shadow.exr")
  local full=0,$REST
  for f in ${COMPARE//,/ }; do [ "$f" -gt "$SWEEP" ] && full+=",$f"; done
  "$CRACKFX" render "${clips[@]}" --fps 24 --frames "1-$SWEEP" --layers output=Beauty,Motion \
    --out "$run/frames/f.####.exr" --quiet
  "$CRACKFX" render "${clips[@]}" --fps 24 --frames "$(echo "$full" | tr ',' '\n' | sort -nu | paste -sd,)" \
    --layers --out "$run/frames/f.####.exr" --quiet
}

for plate in $PLATES; do
  for height in $HEIGHTS; do
    echo "measure.sh: $plate at $height lines" >&2
    render_run "$plate" "$height"
  done
done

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
