#!/bin/sh
# The files and machines a pipeline brings to `crackfx render` and `crackfx demo`, made as a
# pipeline makes them (oiiotool, OpenEXR's own tools): EXRs with a bounding box, overscan, a
# display window off the origin, tiles, MIP levels, several parts, layer-prefixed channels, a
# depth channel infinite where no surface is, lossy compressions; 16-bit, CMYK, DPX and
# multi-page files; limits a farm sets (ulimit -v, ulimit -d). Each case checks the
# exit status, a word of the message, no crash text and, for a file that should read as
# another, that the plug-in got the same image (the input hash in the frame's header). Prints
# one line per case:
#   ID  yes|no  EXIT  first line of stderr
# and exits 1 when any case fails.
#   sh pipeline_files.sh CRACKFX [WORKDIR]
set -u
. "$(dirname "$0")/case_setup.sh"
case_setup pipeline_files.sh "$@"
rm -rf o v && mkdir -p o v
q() { oiiotool "$@" >/dev/null 2>&1 || { echo "cannot make a file: oiiotool $*"; exit 1; }; }
q $in/fh.exr --trim -o v/fh_bbox.exr
q $in/plate.exr --crop 200x100+60+40 -o v/plate_bbox.exr
q $in/plate.exr --crop 200x100+60+40 --crop 320x180+0+0 -o v/plate_bbox_full.exr
q $in/plate.exr --resize 360x220 --origin -20-20 --fullsize 320x180+0+0 -o v/plate_overscan.exr
q $in/plate.exr --resize 360x220 --crop 320x180+20+20 --origin +0+0 --fullsize 320x180+0+0 \
  -o v/plate_overscan_full.exr
q $in/plate.exr --origin +100+50 --fullsize 320x180+100+50 -o v/plate_moved.exr
q $in/plate.exr --tile 64 64 -o v/plate_tiled.exr
q $in/plate.exr -otex v/plate_mip.exr
q $in/plate.exr -d half -o v/plate_half.exr
for c in piz pxr24 rle zips dwaa b44; do q $in/plate.exr -d half --compression $c -o v/plate_$c.exr; done
q $in/plate.exr $in/background.exr --siappend -o v/plate_parts.exr
q $in/plate.exr --chnames beauty.R,beauty.G,beauty.B,beauty.A -o v/plate_beauty.exr
q $in/plate.exr --ch R,G,B,A,Z=1 --mulc 1,1,1,1,1e30 --mulc 1,1,1,1,1e30 -o v/plate_depth_inf.exr
q $in/plate.exr --mulc 100000 -d half -o v/plate_half_inf.exr
q $in/plate.exr --ch R,G,B $in/fh.exr --chappend --chnames R,G,B,A -o v/fh_in_alpha.exr
q $in/plate.exr --unpremult --colorconvert linear sRGB -d uint16 -o v/plate16.tif
q $in/plate.exr --unpremult --colorconvert linear sRGB -d uint16 -o v/plate16.png
q $in/plate.exr --ch R,G,B --colorconvert linear sRGB -d uint8 -o v/plate_rgb8.tif
q v/plate_rgb8.tif v/plate_rgb8.tif --siappend -o v/plate_pages.tif
clips() { echo "--clip Source=${1:-$in/plate.exr} --clip FrontMatte=${2:-$in/fh.exr} --clip BackMatte=$in/bh.exr"; }
params="--params $in/params.json --set frontCellCount=8 --set backCellCount=8"
shot="$params --frames 0"
falling="$params --frames 30"  # the pieces ray-traced: the ray tracer's threads at work
# The input hash of clip CLIP in frame FILE.
hash() { exrheader "$1" 2>/dev/null | sed -n "s/^crackfx:input:$2 (type string): \"\(.*\)\"/\1/p"; }

# run ID EXPECTED-EXIT WORD -- COMMAND...: WORD must be in stderr ("" for none).
run() {
  id=$1 want=$2 word=$3
  shift 4
  timeout 60 "$@" >"$id.out" 2>"$id.err" </dev/null
  got=$?
  ok=yes
  [ "$got" -eq "$want" ] || ok=no
  if [ -n "$word" ] && ! grep -q -- "$word" "$id.err"; then ok=no; fi
  if grep -q -i 'terminate\|abort\|segmentation\|bad_alloc\|std::\|reinstall' "$id.err"; then ok=no; fi
  [ -z "$(find o -name '.*tmp-*' 2>/dev/null)" ] || ok=no
  [ $ok = yes ] || failures=$((failures + 1))
  printf '%-24s %-4s %3d  %s\n' "$id" "$ok" "$got" "$(head -c 300 "$id.err" | head -n 1)"
}
# same ID CLIP FILE [AS-FILE] [WORD]: FILE given as clip CLIP renders, and the plug-in gets the
# image AS-FILE gives (default: the demo's own), so the frames are the same.
same() {
  id=$1 clip=$2 file=$3 as=${4:-} word=${5:-}
  s=$in/plate.exr f=$in/fh.exr rs=$in/plate.exr rf=$in/fh.exr
  case $clip in Source) s=$file rs=${as:-$rs} ;; FrontMatte) f=$file rf=${as:-$rf} ;; esac
  "$cfx" render $(clips "$rs" "$rf") $shot --quiet --out "o/$id.as.####.exr" 2>/dev/null
  run "$id" 0 "$word" -- "$cfx" render $(clips "$s" "$f") $shot --out "o/$id.####.exr"
  a=$(hash "o/$id.0000.exr" "$clip") b=$(hash "o/$id.as.0000.exr" "$clip")
  if [ -z "$a" ] || [ "$a" != "$b" ]; then
    failures=$((failures + 1))
    echo "$id: the plug-in got another image ($a, not $b)"
  fi
}

same matte-bbox FrontMatte v/fh_bbox.exr
same plate-bbox Source v/plate_bbox.exr v/plate_bbox_full.exr
same plate-overscan Source v/plate_overscan.exr v/plate_overscan_full.exr
same plate-moved Source v/plate_moved.exr
same plate-tiled Source v/plate_tiled.exr
same plate-mipmapped Source v/plate_mip.exr
for c in piz pxr24 rle zips; do same plate-$c Source v/plate_$c.exr v/plate_half.exr; done
run plate-dwaa 0 "" -- "$cfx" render $(clips v/plate_dwaa.exr) $shot --out o/dwaa.####.exr
run plate-b44 0 "" -- "$cfx" render $(clips v/plate_b44.exr) $shot --out o/b44.####.exr
same plate-parts Source v/plate_parts.exr "" "only the first, 'subimage00', is read"
same plate-layer-prefix Source v/plate_beauty.exr
same plate-depth-infinite Source v/plate_depth_inf.exr
same matte-in-alpha FrontMatte v/fh_in_alpha.exr
same plate-pages-tiff Source v/plate_pages.tif v/plate_rgb8.tif "2 subimages (pages): only the first"
run plate-16bit-tiff 0 "" -- "$cfx" render $(clips v/plate16.tif) $shot --out o/t16.####.exr
run plate-16bit-png 0 "" -- "$cfx" render $(clips v/plate16.png) $shot --out o/p16.####.exr
run plate-half-infinite 1 "NaN or infinite" -- "$cfx" render $(clips v/plate_half_inf.exr) $shot --out o/inf.####.exr

# Limits a farm sets. An address-space limit a little above what a render of EXRs needs is too
# little once OpenImageIO's libraries are mapped (a PNG clip, the demo's pictures): refused at
# once, where a frame of falling pieces hung at exit once written (and the demo aborted on
# std::bad_alloc). A data-size limit below what the threads and the frame take aborted the
# process (std::system_error) or hung it at exit: at 100000 KiB here, and at 400000 KiB for a
# frame of the house's own 1920x1080 inputs (these 320x180 ones padded to 1920x1080 render at
# that limit, so the refusal asks for some margin).
png="--clip Source=$in/plate.png --clip FrontMatte=$in/fh.png --clip BackMatte=$in/bh.png"
run png-ulimit-v 1 "ulimit -v" -- sh -c "ulimit -v 850000 && exec $cfx render $png $falling --out o/pv.####.exr"
run demo-ulimit-v 1 "ulimit -v" -- sh -c "ulimit -v 400000 && exec $cfx demo house --size 320x180 --frames 0 --out o/dv"
run render-ulimit-d 1 "data-size limit (ulimit -d 100000" -- sh -c "ulimit -d 100000 && exec $cfx render $(clips) $falling --out o/rd.####.exr"
run render-ulimit-d-frame 1 "for a 1920x1080 frame" -- sh -c "ulimit -d 400000 && exec $cfx render $(clips) $falling --size 1920x1080 --out o/rdf.####.exr"
run demo-ulimit-d 1 "ulimit -d" -- sh -c "ulimit -d 150000 && exec $cfx demo house --size 320x180 --frames 0 --out o/dd"
run render-ulimit-d-enough 0 "" -- sh -c "ulimit -d 2097152 && exec $cfx render $(clips) $falling --out o/rde.####.exr"

echo "failures: $failures"
[ $failures -eq 0 ]
