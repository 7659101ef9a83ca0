#!/usr/bin/env bash
# The art tools on the command line: what they write, and a clear message with a non-zero exit
# for each mistake a user can make.
#   cli_test.sh BIN_DIR WORK_DIR
set -uo pipefail
BIN=$1 WORK=$2
rm -rf "$WORK" && mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# expect STATUS TEXT COMMAND...: the command exits with STATUS and prints TEXT (stdout or stderr).
expect() {
  local status=$1 text=$2 out rc
  shift 2
  out=$("$@" 2>&1); rc=$?
  [ "$rc" -eq "$status" ] || fail "$* exited $rc, not $status: $out"
  case "$out" in *"$text"*) ;; *) fail "$* did not say '$text': $out" ;; esac
}

[ "$("$BIN/crackfx_art" list | wc -l)" -eq 52 ] || fail "crackfx_art list does not list fifty-two plates"
expect 0 "vase    soft" "$BIN/crackfx_art" list
expect 0 "usage: crackfx_art list" "$BIN/crackfx_art" --help

expect 0 "" "$BIN/crackfx_art" write ball --height 48 --out "$WORK/ball"
for f in plate.exr fh.exr bh.exr clean.exr facts.json; do
  [ -s "$WORK/ball/$f" ] || fail "write ball did not write $f"
done
[ ! -e "$WORK/ball/shadow.exr" ] || fail "ball has no painted shadow, yet shadow.exr was written"
grep -q '"shadow": null' "$WORK/ball/facts.json" || fail "ball's facts name a shadow file"
grep -q '"width": 85' "$WORK/ball/facts.json" || fail "a 48-line plate is not 85 pixels wide"
expect 0 "" "$BIN/crackfx_art" write bottle --height 48 --out "$WORK/ball" --threads 2
[ -s "$WORK/ball/shadow.exr" ] || fail "bottle's shadow.exr is missing"
grep -q '"shadow": "shadow.exr"' "$WORK/ball/facts.json" || fail "bottle's facts omit its shadow"
expect 0 "" "$BIN/crackfx_art" write ball --height 48 --out "$WORK/ball"
[ ! -e "$WORK/ball/shadow.exr" ] || fail "an earlier plate's shadow.exr was left beside ball"
ls -a "$WORK/ball" | grep -q tmp && fail "a temporary file was left behind"

expect 1 "unknown plate 'nosuch': \`crackfx_art list\` names them" \
  "$BIN/crackfx_art" write nosuch --height 48 --out "$WORK/nosuch"
[ ! -e "$WORK/nosuch" ] || fail "a folder was made for an unknown plate"
expect 2 "--height must be a whole number of lines from 16 to 8192, not '5'" \
  "$BIN/crackfx_art" write ball --height 5 --out "$WORK/x"
expect 2 "--height must be" "$BIN/crackfx_art" write ball --height 12a --out "$WORK/x"
expect 2 "write needs --out FOLDER" "$BIN/crackfx_art" write ball --height 48
expect 2 "write needs --height LINES" "$BIN/crackfx_art" write ball --out "$WORK/x"
expect 2 "--out needs a value" "$BIN/crackfx_art" write ball --height 48 --out
expect 2 "unknown command 'draw'" "$BIN/crackfx_art" draw
touch "$WORK/file"
expect 1 "cannot make the folder '$WORK/file/x'" "$BIN/crackfx_art" write ball --height 48 --out "$WORK/file/x"

M="$BIN/crackfx_art_measure"
expect 0 "usage: crackfx_art_measure run" "$M" --help
expect 2 "run needs --sweep and --rest" "$M" run "$WORK/run"
expect 2 "--sweep takes FIRST-LAST frames (e.g. 0-60), not '9'" "$M" run "$WORK/run" --sweep 9 --rest 1
expect 2 "--rest takes frames separated by commas, not '1,x'" "$M" run "$WORK/run" --sweep 0-1 --rest 1,x
expect 1 "cannot read '$WORK/run/art/plate.exr'" "$M" run "$WORK/run" --sweep 0-1 --rest 2
expect 1 "has no channel 'fragments.A': render it with the outputs that write it" \
  "$M" hole "$WORK/ball" "$WORK/ball/plate.exr"
expect 2 "compare needs --sweep, --frames, --cells and --pile" "$M" compare "$WORK/a" "$WORK/b"

[ "$failures" -eq 0 ] && echo "all passed"
exit $((failures > 0))
