#!/bin/sh
# Every example the commands' --help prints, run as printed: the command lines under
# "example:" / "examples:" of render, bake and farm, and the --set and --params values of
# render's option list. They run in a folder holding the files they name (the house demo's
# plate and mattes as plate.exr, fh.exr and bh.exr; /shared/ is a folder here), farm slurm with
# --dry-run (it needs no Slurm then). Each must exit 0. Prints one line per example.
#   sh help_examples.sh CRACKFX [WORKDIR]
set -u
cfx=${1:?usage: help_examples.sh CRACKFX [WORKDIR]}
work=${2:-$(mktemp -d)}
case $cfx in /*) ;; *) cfx=$(pwd)/$cfx ;; esac
mkdir -p "$work"
cd "$work" || exit 1
work=$(pwd)
failures=0

if [ ! -f d/house/inputs/plate.exr ]; then
  "$cfx" demo house --size 160x90 --frames 0 --out d >/dev/null 2>&1 || {
    echo "cannot make the demo inputs"; exit 1; }
fi
cp d/house/inputs/plate.exr d/house/inputs/fh.exr d/house/inputs/bh.exr .
rm -rf shared out && mkdir -p shared/cache shared/shot out

# check NAME COMMAND...: runs the command, which must exit 0.
check() {
  name=$1
  shift
  "$@" >"$name.out" 2>"$name.err" </dev/null
  got=$?
  ok=yes
  [ "$got" -eq 0 ] || { ok=no; failures=$((failures + 1)); }
  printf '%-22s %-4s %3d  %s\n' "$name" "$ok" "$got" "$(head -n 1 "$name.err")"
}

# The example lines of one command's --help, each joined from its continuation lines.
examples() {
  "$cfx" "$1" --help | awk '
    /^examples?:$/ { inside = 1; next }
    inside && /^[^ ]/ { inside = 0 }
    inside {
      line = line $0
      if (line ~ /\\$/) { sub(/\\$/, "", line); next }
      print line
      line = ""
    }'
}

count=0
for command in render bake farm; do
  n=0
  examples "$command" > "$command.examples"
  while IFS= read -r line; do
    n=$((n + 1))
    count=$((count + 1))
    # The program is the one under test; /shared is a folder here; Slurm is not needed.
    line=$(printf '%s\n' "$line" | sed -e "s#^ *crackfx #\"\$cfx\" #" -e "s#/shared/#$work/shared/#g" \
      -e 's#farm slurm #farm slurm --dry-run #')
    check "$command-example-$n" sh -c "cfx='$cfx'; eval \"\$0\"" "$line"
  done < "$command.examples"
  [ "$n" -gt 0 ] || { echo "$command --help shows no example"; failures=$((failures + 1)); }
done

# The values render's option list gives as examples.
"$cfx" render --help > render.help
set_example=$(grep -o -E -- '--set [a-z][A-Za-z0-9]*=[0-9.,]+' render.help | head -n 1)
python3 - render.help > params-example.json <<'PY'
import re, sys
text = " ".join(open(sys.argv[1]).read().split())
print(re.search(r"--params FILE\.json parameter values, e\.g\. (\{.*?\}\})", text).group(1))
PY
clips="--clip Source=plate.exr --clip FrontMatte=fh.exr --clip BackMatte=bh.exr"
check render-set-example "$cfx" render $clips $set_example --out out/set.exr
check render-params-example "$cfx" render $clips --params params-example.json --out out/params.exr

echo "examples: $count, failures: $failures"
[ $failures -eq 0 ]
