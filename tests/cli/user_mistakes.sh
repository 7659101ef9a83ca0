#!/bin/sh
# User mistakes, made as a user makes them, against `crackfx render`, `bake`, `demo`, `farm` and
# `describe`: each case runs the command and checks its exit status, a word of its message, and
# that no temporary or half-written frame is left. Prints one line per case:
#   ID  yes|no  EXIT  TIME  first line of stderr
# and exits 1 when any case fails.
#   sh user_mistakes.sh CRACKFX [WORKDIR]
# FULL=1 adds the slower cases (a render of cells, signals, two renders at once) and, as root,
# a read-only output folder and Cache Folder and a full disk (tmpfs mounts): about a minute.
set -u
cfx=${1:?usage: user_mistakes.sh CRACKFX [WORKDIR]}
work=${2:-$(mktemp -d)}
mkdir -p "$work"
cd "$work" || exit 1
failures=0
# Cases that render a shot's cells (about a second each): with FULL=1 only.
SLOW_CASES="cache-is-file cache-read-only cache-corrupt cache-foreign matte-inverted
  backmatte-inverted matte-palette-png matte-rgb-bigger matte-small matte-aspect"

# The inputs: the house demo at 320x180, and broken files made from it.
if [ ! -f d/house/inputs/plate.exr ]; then
  "$cfx" demo house --size 320x180 --frames 0 --out d >/dev/null 2>&1 || {
    echo "cannot make the demo inputs"; exit 1; }
fi
in=d/house/inputs
mkdir -p f o "o/a shot"
python3 - "$in" f <<'PY'
import struct, sys, zlib
src, dst = sys.argv[1], sys.argv[2]
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
def png(path, w, h, rows, colour_type, bit_depth=8, extra=b""):
    raw = b"".join(b"\0" + r for r in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, bit_depth, colour_type, 0, 0, 0))
                + extra + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
# A palette PNG with transparency (tRNS): white opaque over the object, transparent elsewhere.
w, h = 320, 180
rows = [bytes(1 if 100 <= x < 220 and 40 <= y < 140 else 0 for x in range(w)) for y in range(h)]
png(dst + "/palette.png", w, h, rows, 3, extra=chunk(b"PLTE", bytes([0, 0, 0, 255, 255, 255])) + chunk(b"tRNS", bytes([0, 255])))
# A matte black over the object, white around it (an inverted Roto), and its complement of a
# back matte.
rows = [bytes(0 if 100 <= x < 220 and 40 <= y < 140 else 255 for x in range(w)) for y in range(h)]
png(dst + "/inverted.png", w, h, rows, 0)
# A truncated EXR and a file that is not an image at all.
data = open(src + "/plate.exr", "rb").read()
open(dst + "/truncated.exr", "wb").write(data[: len(data) // 3])
open(dst + "/text.exr", "w").write("this is not an image\n")
open(dst + "/empty.exr", "wb").close()
PY
[ -f f/small.png ] || oiiotool "$in"/fh.png --resize 160x90 -o f/small.png
[ -f f/square.png ] || oiiotool "$in"/fh.png --resize 180x180 -o f/square.png
[ -f f/rgbmatte.png ] || oiiotool "$in"/fh.png --ch 0,0,0 --resize 640x360 -o f/rgbmatte.png
[ -f f/one.exr ] || oiiotool --create 1x1 4 --addc 1 -o f/one.exr
[ -f f/huge.exr ] || oiiotool --create 16x16 4 --fullsize 20000x20000 -o f/huge.exr
[ -f f/outside.exr ] || oiiotool "$in"/plate.exr --origin +5000+5000 -o f/outside.exr
[ -f f/nan.exr ] || oiiotool "$in"/plate.exr --subc 0.5 --powc 0.5 -o f/nan.exr
[ -f f/nanmatte.exr ] || oiiotool "$in"/fh.exr --subc 0.5 --powc 0.5 -o f/nanmatte.exr
[ -f f/black.exr ] || oiiotool "$in"/fh.exr --mulc 0 -o f/black.exr
[ -f f/bright.exr ] || oiiotool "$in"/plate.exr --mulc 100000 -o f/bright.exr
mkdir -p f/folder.exr
printf '{"frontCellCount": 12,}' > f/syntax.json
printf '{"frontCellCount": "many"}' > f/types.json
printf '{"frontCelCount": 12}' > f/unknown.json
printf '[1, 2, 3]' > f/array.json

clips="--clip Source=$in/plate.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr"
shot="$clips --params $in/params.json --set frontCellCount=8 --set backCellCount=8"

# run ID EXPECTED-EXIT WORD OUTDIR -- COMMAND...: EXPECTED-EXIT "!0" is any failure; WORD must
# be in stderr ("" for none); OUTDIR (or -) must hold no temporary file afterwards.
run() {
  id=$1 want=$2 word=$3 dir=$4
  shift 5
  case " $SLOW_CASES " in *" $id "*) [ "${FULL:-0}" = 1 ] || return 0 ;; esac
  t0=$(date +%s%N)
  "$@" >"$id.out" 2>"$id.err" </dev/null
  got=$?
  ms=$((($(date +%s%N) - t0) / 1000000))
  ok=yes
  case $want in
    '!0') [ "$got" -ne 0 ] || ok=no ;;
    *) [ "$got" -eq "$want" ] || ok=no ;;
  esac
  if [ -n "$word" ] && ! grep -q -- "$word" "$id.err"; then ok=no; fi
  if grep -q -i 'terminate\|abort\|segmentation\|bad_alloc\|std::' "$id.err"; then ok=no; fi
  # Each problem is said once: no message twice, whether the host or the plug-in says it.
  if [ -n "$(sed -E 's/^crackfx: ([^ :]+ )?(error|warning|message|log): //' "$id.err" |
    sort | uniq -d)" ]; then ok=no; fi
  if [ "$dir" != - ] && [ -n "$(find "$dir" -name '.*tmp-*' 2>/dev/null)" ]; then ok=no; fi
  [ $ok = yes ] || failures=$((failures + 1))
  printf '%-28s %-4s %3d %5dms  %s\n' "$id" "$ok" "$got" "$ms" "$(head -c 300 "$id.err" | head -n 1)"
}
r() { "$cfx" render "$@"; }

run clip-typo '!0' "Sourc" - -- r --clip Sourc=$in/plate.exr --clip FrontMatte=$in/fh.exr --out o/a.exr
run clip-no-equals '!0' "--clip" - -- r --clip $in/plate.exr --out o/a.exr
run clip-missing-file 1 "No such file" - -- r --clip Source=$in/nope.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run clip-folder 1 "folder" - -- r --clip Source=f/folder.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run clip-text-file 1 "Source" - -- r --clip Source=f/text.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run clip-empty-file 1 "Source" - -- r --clip Source=f/empty.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run clip-truncated-exr 1 "corrupt or truncated" - -- r --clip Source=f/truncated.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run no-frontmatte 1 "FrontMatte" - -- r --clip Source=$in/plate.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run set-unknown '!0' "frontCellCount" - -- r $shot --set frontCelCount=10 --out o/a.exr
run set-no-value '!0' "frontCellCount" - -- r $shot --set frontCellCount --out o/a.exr
run set-unit '!0' "crackWidth" - -- r $shot --set crackWidth=2px --out o/a.exr
run set-comma-decimal '!0' "crackWidth" - -- r $shot --set crackWidth=0,5 --out o/a.exr
run cells-negative '!0' "frontCellCount" - -- r $shot --set frontCellCount=-5 --out o/a.exr
run cells-huge '!0' "frontCellCount" - -- r $shot --set frontCellCount=100000000 --out o/a.exr
run cells-float '!0' "frontCellCount" - -- r $shot --set frontCellCount=7.5 --out o/a.exr
run value-nan '!0' "crackWidth" - -- r $shot --set crackWidth=nan --out o/a.exr
run choice-unknown '!0' "output" - -- r $shot --set output=Depht --out o/a.exr
run key-bad-frame '!0' "crackWidth" - -- r $shot --set crackWidth@x=2 --out o/a.exr
run frames-backwards '!0' "10-1" - -- r $shot --frames 10-1 --out o/a.####.exr
run frames-letters '!0' "a-b" - -- r $shot --frames a-b --out o/a.####.exr
run frames-billion '!0' "1000000" - -- r $shot --frames 1-1000000000 --out o/a.####.exr
run frames-million 1 "more than the 100000" - -- r $shot --frames 1-1000000 --out o/a.####.exr
run farm-frames-million 2 "more than the 100000" - -- "$cfx" farm chunks --cache c -- render $shot --frames 1-1000000 --out o/farm.####.exr
run frames-empty '!0' "frame range" - -- r $shot --frames "" --out o/a.####.exr
run frames-step-zero '!0' "x0" - -- r $shot --frames 1-10x0 --out o/a.####.exr
run out-no-pattern 1 "####" - -- r $shot --frames 0-2 --out o/a.exr
run out-missing-folder 1 "mkdir -p o/new/deeper" o -- r $shot --frames 0 --out o/new/deeper/a.####.exr
run out-not-exr '!0' "" - -- r $shot --frames 0 --out o/a.####.png
run out-is-input 1 "Source" - -- r $shot --frames 0 --out $in/plate.exr
run out-is-folder 1 "folder" - -- r $shot --frames 0 --out f/folder.exr
long=$(printf '%0235d' 0)
run out-name-too-long 1 "choose a shorter --out" o -- r $shot --frames 0 --out o/$long.####.exr
run out-name-spaces-unicode 0 "wrote 1 frame" o -- r $shot --frames 0 --out "o/a shot/ünï ✓.####.exr"
run threads-zero '!0' "--threads" - -- r $shot --threads 0 --out o/a.exr
run threads-letters '!0' "--threads" - -- r $shot --threads many --out o/a.exr
run scale-zero '!0' "--render-scale" - -- r $shot --render-scale 0 --out o/a.exr
run scale-big '!0' "--render-scale" - -- r $shot --render-scale 2 --out o/a.exr
run fps-zero '!0' "--fps" - -- r $shot --fps 0 --out o/a.exr
run compression-typo '!0' "zipp" - -- r $shot --compression zipp --out o/a.exr
run option-typo 2 "--frame" - -- r $shot --frame 1 --out o/a.exr
run params-missing 1 "nope.json" - -- r $clips --params f/nope.json --out o/a.exr
run params-syntax 1 "syntax.json" - -- r $clips --params f/syntax.json --out o/a.exr
run params-types 1 "frontCellCount" - -- r $clips --params f/types.json --out o/a.exr
run params-unknown 1 "frontCelCount" - -- r $clips --params f/unknown.json --out o/a.exr
run params-array 1 "array.json" - -- r $clips --params f/array.json --out o/a.exr
run matte-small 0 "FrontMatte is 160x90" o -- r --clip Source=$in/plate.exr --clip FrontMatte=f/small.png --clip BackMatte=$in/bh.exr --set frontCellCount=8 --out o/small.exr
run matte-aspect 0 "FrontMatte is 180x180" o -- r --clip Source=$in/plate.exr --clip FrontMatte=f/square.png --clip BackMatte=$in/bh.exr --set frontCellCount=8 --out o/square.exr
run matte-rgb-bigger 0 "FrontMatte is 640x360" o -- r --clip Source=$in/plate.exr --clip FrontMatte=f/rgbmatte.png --clip BackMatte=$in/bh.exr --set frontCellCount=8 --out o/rgb.exr
run matte-black 1 "FrontMatte is empty" - -- r --clip Source=$in/plate.exr --clip FrontMatte=f/black.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run matte-palette-png 0 "" o -- r --clip Source=$in/plate.exr --clip FrontMatte=f/palette.png --clip BackMatte=$in/bh.exr --set frontCellCount=8 --out o/palette.exr
run matte-inverted 0 "invert it" o -- r --clip Source=$in/plate.exr --clip FrontMatte=f/inverted.png --clip BackMatte=$in/bh.exr --set frontCellCount=8 --out o/inverted.exr
run backmatte-inverted 0 "BackMatte covers" o -- r --clip Source=$in/plate.exr --clip FrontMatte=f/palette.png --clip BackMatte=f/inverted.png --set frontCellCount=8 --set backCellCount=8 --out o/inverted-back.exr
run plate-1x1 0 "" - -- r --clip Source=f/one.exr --clip FrontMatte=f/one.exr --clip BackMatte=f/one.exr --out o/a.exr
run plate-20000-header 1 "20000" - -- env CRACKFX_MEMORY_LIMIT=2G "$cfx" render --clip Source=f/huge.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run plate-outside-window 0 "outside its display window" - -- r --clip Source=f/outside.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run plate-nan 1 "NaN" - -- r --clip Source=f/nan.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run matte-nan 1 "NaN" - -- r --clip Source=$in/plate.exr --clip FrontMatte=f/nanmatte.exr --clip BackMatte=$in/bh.exr --out o/a.exr
run background-nan 1 "NaN" - -- r $shot --clip Background=f/nan.exr --out o/a.exr
run plate-bright 0 "65504" o -- r --clip Source=f/bright.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --set frontCellCount=8 --out o/bright.exr
run plate-bright-float 0 "" o -- r --clip Source=f/bright.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr --set frontCellCount=8 --float --out o/bright-float.exr
run resume-corrupt 0 "" o -- sh -c "head -c 500 $in/plate.exr > o/r.0000.exr && $cfx render $shot --frames 0 --resume --out o/r.####.exr"
run cache-corrupt 0 "" - -- sh -c "mkdir -p c/bad && $cfx bake $shot --set cacheFolder=c/bad >/dev/null 2>&1; for f in c/bad/*.bin; do head -c 100 \$f > \$f.cut && mv \$f.cut \$f; done; $cfx render $shot --set cacheFolder=c/bad --frames 30 --out o/c2.####.exr"
run cache-foreign 0 "" - -- sh -c "mkdir -p c/foreign && $cfx bake $clips --set frontCellCount=9 --set cacheFolder=c/foreign >/dev/null 2>&1; for f in c/foreign/*.bin; do cp \$f c/foreign/crackfx-sim-0000000000000000.bin; done; $cfx render $shot --set cacheFolder=c/foreign --frames 30 --out o/c3.####.exr"
run cache-is-file 0 "is a file, not a folder" - -- r $shot --set cacheFolder=$in/params.json --frames 30 --out o/c4.####.exr
run bake-no-cache '!0' "Cache Folder" - -- "$cfx" bake $shot
run bake-typo '!0' "frontCelCount" - -- "$cfx" bake $shot --set frontCelCount=3 --set cacheFolder=c
run demo-unknown 2 "castle" - -- "$cfx" demo castle --out o/demo
run demo-bad-size 2 "--size" - -- "$cfx" demo house --size 320by180 --out o/demo
run demo-zero-size 2 "--size" - -- "$cfx" demo house --size 0x0 --out o/demo
run describe-unknown 1 "org.crackfx.Nope" - -- "$cfx" describe org.crackfx.Nope
run describe-bad-bundle 1 "nope.ofx.bundle" - -- "$cfx" describe nope.ofx.bundle
run farm-no-separator 2 "--" - -- "$cfx" farm chunks render $shot --frames 0-9 --out o/farm.####.exr
run farm-bad-chunk 2 "--chunk" - -- "$cfx" farm chunks --chunk 0 -- render $shot --frames 0-9 --out o/farm.####.exr
run farm-unknown-kind '!0' "slurm or chunks" - -- "$cfx" farm pbs -- render $shot --frames 0-9 --out o/farm.####.exr
run command-typo 2 "rendr" - -- "$cfx" rendr $shot
run plugin-missing 1 "nope.ofx.bundle" - -- r --plugin nope.ofx.bundle --effect com.example.x --clip Source=$in/plate.exr --out o/a.exr

# Signals in the middle of a render: the frame in progress is not written, no temporary file
# stays, the status says which signal.
signal_case() {
  id=$1 sig=$2 code=$3
  rm -rf "o/$id"
  mkdir -p "o/$id"
  "$cfx" render $shot --frames 30-400 --out "o/$id/s.####.exr" >"$id.out" 2>"$id.err" </dev/null &
  pid=$!
  sleep 1.5
  kill -s "$sig" $pid
  wait $pid
  got=$?
  ok=yes
  [ "$got" -eq "$code" ] || ok=no
  grep -q "stopped by SIG$sig" "$id.err" || ok=no
  [ -z "$(find "o/$id" -name '.*tmp-*')" ] || ok=no
  for f in "o/$id"/*.exr; do
    [ -e "$f" ] || continue
    oiiotool --stats "$f" >/dev/null 2>&1 || ok=no
  done
  [ $ok = yes ] || failures=$((failures + 1))
  printf '%-28s %-4s %3d  %s\n' "$id" "$ok" "$got" "$(head -n 1 "$id.err")"
}
if [ "${FULL:-0}" = 1 ]; then
  signal_case sigterm TERM 143
  signal_case sigint INT 130
fi

if [ "${FULL:-0}" = 1 ]; then
# Two renders of one shot into one file at once: both finish, the file is whole.
rm -rf o/twice && mkdir -p o/twice
"$cfx" render $shot --frames 30 --out o/twice/t.####.exr >twice1.err 2>&1 &
p1=$!
"$cfx" render $shot --frames 30 --out o/twice/t.####.exr >twice2.err 2>&1
s2=$?
wait $p1
s1=$?
ok=yes
[ $s1 -eq 0 ] && [ $s2 -eq 0 ] || ok=no
oiiotool --stats o/twice/t.0030.exr >/dev/null 2>&1 || ok=no
[ -z "$(find o/twice -name '.*tmp-*')" ] || ok=no
[ $ok = yes ] || failures=$((failures + 1))
printf '%-28s %-4s %3d  %s\n' two-renders-one-file $ok $s1 "$(head -n 1 twice1.err)"
fi

# A read-only output folder and Cache Folder (a read-only tmpfs: a permission alone does not
# stop root), a full disk (a 2 MB tmpfs), when this user may mount them (FULL=1).
if [ "${FULL:-0}" = 1 ] && mkdir -p ro && mount -t tmpfs -o ro,size=1m tmpfs ro 2>/dev/null; then
  run out-read-only 1 "read-only file system" ro -- r $shot --frames 0 --out ro/a.####.exr
  run cache-read-only 0 "Cache Folder" - -- r $shot --set cacheFolder=ro --frames 30 --out o/c5.####.exr
  umount ro
fi
if [ "${FULL:-0}" = 1 ] && mkdir -p /tmp/full && mount -t tmpfs -o size=2m tmpfs /tmp/full 2>/dev/null; then
  head -c 1900000 /dev/zero > /tmp/full/filler
  run disk-full 1 "No space left" /tmp/full -- r $shot --frames 0-3 --out /tmp/full/a.####.exr
  ls -la /tmp/full > disk-full.ls
  umount /tmp/full
fi

echo "failures: $failures"
[ $failures -eq 0 ]
