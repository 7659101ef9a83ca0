# Sourced by the case scripts beside it, then `case_setup SCRIPT CRACKFX [WORKDIR]`: sets $cfx
# (CRACKFX, made absolute), $work (WORKDIR, or a fresh temporary folder) and enters it, starts
# $failures at 0, and draws the house demo's inputs at 320x180 into d/ once (kept for reruns in
# the same WORKDIR), naming their folder $in.
case_setup() {
  cfx=${2:?usage: $1 CRACKFX [WORKDIR]}
  case $cfx in /*) ;; *) cfx=$(pwd)/$cfx ;; esac
  work=${3:-$(mktemp -d)}
  mkdir -p "$work"
  cd "$work" || exit 1
  failures=0
  if [ ! -f d/house/inputs/plate.exr ]; then
    "$cfx" demo house --size 320x180 --frames 0 --out d >/dev/null 2>&1 || {
      echo "cannot make the demo inputs"; exit 1; }
  fi
  in=d/house/inputs
}
