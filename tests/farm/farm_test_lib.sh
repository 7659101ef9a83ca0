# What both Slurm tests share: a cluster of their own (cluster.sh), a small shot made by
# `crackfx demo`, its render options, and a frame-by-frame comparison with a local render.
#   farm_test_lib.sh is sourced with CRACKFX (the program) set.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/cluster.sh"

WORK=""
finish() {
  local status=$?
  cluster_stop
  [ -n "$WORK" ] && [ -z "${KEEP_CLUSTER_DIR:-}" ] && rm -rf "$WORK"
  exit $status
}
trap finish EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The shot: the house demo's inputs at SIZE, every option a render takes, in SHOT (an array).
make_shot() {
  local size=$1
  WORK=$(mktemp -d /tmp/crackfx-farm-test.XXXXXX) || fail "no temporary folder"
  cd "$WORK" || fail "cannot enter $WORK"
  "$CRACKFX" demo house --size "$size" --frames 0 --out demo --quiet || fail "crackfx demo failed"
  local in=demo/house/inputs
  SHOT=(--clip Source=$in/plate.exr --clip Background=$in/background.exr
    --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --clip ShadowMatte=$in/shadow.exr
    --params $in/params.json --fps 24)
  mkdir -p farm local
}

# Every frame of FRAMES (a list) in farm/ has the pixels of the same frame in local/, bit for bit.
same_frames_as_local() {
  local frame name
  "$CRACKFX" render "${SHOT[@]}" --frames "$1" --out local/h.####.exr --quiet ||
    fail "the local render failed"
  for name in local/h.*.exr; do
    frame=farm/${name#local/}
    [ -f "$frame" ] || fail "the farm did not write $frame"
    idiff -q -fail 0 -failpercent 0 -hardfail 0 -warn 0 "$name" "$frame" >/dev/null ||
      fail "$frame differs from the local render ($(idiff -fail 0 "$name" "$frame" | tail -3))"
  done
  echo "every frame is bit-identical to the local render ($(ls local | wc -l) frames)"
}
