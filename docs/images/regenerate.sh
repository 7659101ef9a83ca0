#!/bin/sh
# Regenerates the README's pictures from the built-in demo at its own size (960x540, so they
# show exactly what `./setup.sh demo` renders): the three contact sheets, 960 pixels wide, and
# one frame of the house coming down. Run from the top of the repository after a build:
#   docs/images/regenerate.sh [BUILD_DIR]      (default build; renders into out/readme/)
set -eu
build=${1:-build}
out=out/readme
"$build/bin/crackfx" demo --out "$out" --sheet-width 960
for scene in bowl house statue; do
  cp "$out/$scene/${scene}_sheet.png" docs/images/
done
oiiotool "$out/house/frames/house.0030.exr" --ch R,G,B --colorconvert linear sRGB -d uint8 \
  -o docs/images/house_0030.png
ls -l docs/images/*.png
