# The shot the measurement scripts time (tests/farm/measure.sh, bench/blender/compare.sh): the
# house demo's inputs at 1920x1080 with 170 + 130 cells (about 300 pieces), 24 fps. Sourced;
# `shot_inputs CRACKFX [SIZE]` draws the inputs into ./demo (at SIZE, default 1920x1080) and sets
# SHOT to the render options.
shot_inputs() {
  "$1" demo house --size "${2:-1920x1080}" --frames 0 --out demo --quiet || return 1
  local in=demo/house/inputs
  SHOT=(--clip Source=$in/plate.exr --clip Background=$in/background.exr
    --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --clip ShadowMatte=$in/shadow.exr
    --params $in/params.json --set frontCellCount=170 --set backCellCount=130 --fps 24)
}

now() { date +%s.%N; }
calc() { awk "BEGIN { printf \"%.2f\", $1 }"; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
