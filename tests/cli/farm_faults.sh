#!/bin/sh
# What a render farm does to `crackfx render`, made as a farm makes it: CPU limits (taskset,
# $SLURM_CPUS_PER_TASK, --threads beyond the CPUs, thread variables of other libraries), an
# address-space limit (ulimit -v), a frame range split across processes, a render killed
# outright and resumed. Each case checks the exit status, a word of the message, and the
# frames' bytes against one plain render's. Prints one line per case:
#   ID  yes|no  EXIT  first line of stderr
# and exits 1 when any case fails.
#   sh farm_faults.sh CRACKFX [WORKDIR]
set -u
. "$(dirname "$0")/case_setup.sh"
case_setup farm_faults.sh "$@"
shot="--clip Source=$in/plate.exr --clip FrontMatte=$in/fh.exr --clip BackMatte=$in/bh.exr
  --params $in/params.json --set frontCellCount=12 --set backCellCount=12"
rm -rf o && mkdir -p o/ref
# The reference: frames before the cracks, cracking, and falling, rendered plainly.
"$cfx" render $shot --frames 0,8,30-33 --quiet --out o/ref/f.####.exr || {
  echo "the reference render failed"; exit 1; }

# report ID OK EXIT ERRFILE
report() {
  [ "$2" = yes ] || failures=$((failures + 1))
  printf '%-30s %-4s %3d  %s\n' "$1" "$2" "$3" "$(head -n 1 "$4" 2>/dev/null)"
}
# same DIR: every frame of DIR is the reference's, byte for byte, and no temporary file is left.
same() {
  for f in o/ref/*.exr; do
    [ -e "$1/${f##*/}" ] || continue
    cmp -s "$f" "$1/${f##*/}" || return 1
  done
  [ -z "$(find "$1" -name '.*tmp-*')" ]
}

# cpus ID WORD [ENV...] -- RENDER-OPTIONS: the render says WORD with --verbose, exits 0 and
# writes the reference's bytes.
cpus() {
  id=$1 word=$2
  shift 2
  envs=""
  while [ "$1" != -- ]; do envs="$envs $1"; shift; done
  shift
  rm -rf "o/$id" && mkdir -p "o/$id"
  env $envs "$cfx" render $shot --frames 30 --verbose "$@" --out "o/$id/f.####.exr" \
    >"$id.out" 2>"$id.err" </dev/null
  got=$?
  ok=yes
  [ $got -eq 0 ] && grep -q -- "$word" "$id.err" && same "o/$id" || ok=no
  report "$id" $ok $got "$id.err"
}
cpus threads-default "threads" --
cpus threads-one "on 1 thread " -- --threads 1
if [ "$(nproc)" -gt 1 ] && taskset -c 0 true 2>/dev/null; then
  cpus taskset-one-cpu "on 1 thread (this process may use 1 CPU, by its CPU affinity)" \
    taskset -c 0 --
  cpus taskset-threads-999 "on 1 thread " taskset -c 0 -- --threads 999
fi
[ "$(nproc)" -gt 1 ] && cpus slurm-cpus-per-task "by \$SLURM_CPUS_PER_TASK" SLURM_CPUS_PER_TASK=1 --
cpus slurm-cpus-not-a-number "threads" SLURM_CPUS_PER_TASK=lots --
cpus other-thread-variables "threads" OMP_NUM_THREADS=1 TBB_NUM_THREADS=64 MKL_NUM_THREADS=3 \
  OPENBLAS_NUM_THREADS=1 --

# Two nodes rendering halves of a range into one folder and one Cache Folder at once: the
# frames of one plain render, byte for byte.
# (The reference names the same Cache Folder: its value is in every frame's header.)
rm -rf o/split o/splitref c/split && mkdir -p o/split o/splitref c/split
"$cfx" render $shot --set cacheFolder=c/split --frames 0,8,30-33 --quiet \
  --out o/splitref/f.####.exr 2>split0.err
rm -f c/split/*
"$cfx" render $shot --set cacheFolder=c/split --frames 30,31 --quiet --out o/split/f.####.exr \
  2>split1.err &
p1=$!
"$cfx" render $shot --set cacheFolder=c/split --frames 33,32,8,0 --quiet \
  --out o/split/f.####.exr 2>split2.err
s2=$?
wait $p1
s1=$?
ok=yes
for f in o/splitref/*.exr; do cmp -s "$f" "o/split/${f##*/}" || ok=no; done
[ $s1 -eq 0 ] && [ $s2 -eq 0 ] && [ "$(ls o/split | wc -l)" -eq 6 ] || ok=no
[ -z "$(find o/split c/split -name '.*tmp-*')" ] || ok=no
report split-range-one-cache $ok $s1 split1.err

# A render killed outright (SIGKILL: a dead node) mid-sequence, then resumed: every frame whole
# and the plain render's, no temporary file left.
rm -rf o/kill && mkdir -p o/kill
"$cfx" render $shot --frames 30-33,0,8,34-200 --out o/kill/f.####.exr >/dev/null 2>&1 &
pid=$!
sleep 1
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
before=$(ls o/kill | wc -l)
"$cfx" render $shot --frames 30-33,0,8,34-200 --resume --out o/kill/f.####.exr 2>kill.err
got=$?
echo "$before frames before the kill" >>kill.err
ok=yes
[ $got -eq 0 ] && same o/kill && [ "$before" -lt 173 ] && [ "$(ls o/kill | wc -l)" -eq 173 ] || ok=no
for f in o/kill/*.exr; do oiiotool --stats "$f" >/dev/null 2>&1 || ok=no; done
report kill-9-then-resume $ok $got kill.err

# Frames are created as every program creates files, 0666 less the umask; an odd time zone or
# locale (comma decimals, when de_DE can be made) changes no byte and no number's reading.
for mask in 002 022 077; do
  rm -rf "o/umask$mask" && mkdir -p "o/umask$mask"
  (umask $mask && "$cfx" render $shot --frames 30 --quiet --out "o/umask$mask/f.####.exr") \
    2>"umask$mask.err"
  got=$?
  want=$(printf '%o' $((0666 & ~0$mask)))
  mode=$(stat -c %a "o/umask$mask/f.0030.exr" 2>/dev/null)
  ok=yes
  [ $got -eq 0 ] && [ "$mode" = "$want" ] && same "o/umask$mask" || ok=no
  echo "mode $mode, umask $mask wants $want" >>"umask$mask.err"
  report "umask-$mask" $ok $got "umask$mask.err"
done
rm -rf o/tz && mkdir -p o/tz
TZ=Pacific/Kiritimati "$cfx" render $shot --frames 30,31 --quiet --out o/tz/f.####.exr 2>tz.err
got=$?
ok=yes && [ $got -eq 0 ] && same o/tz || ok=no
report tz-odd $ok $got tz.err
mkdir -p "$work/locale"
if localedef -i de_DE -f UTF-8 "$work/locale/de_DE.UTF-8" 2>/dev/null ||
  [ -d "$work/locale/de_DE.UTF-8" ]; then
  rm -rf o/de && mkdir -p o/de
  LOCPATH=$work/locale LC_ALL=de_DE.UTF-8 "$cfx" render $shot --set crackWidth=2.5 --fps 24.0 \
    --frames 30 --quiet --out o/de/f.####.exr 2>de.err
  got=$?
  "$cfx" render $shot --set crackWidth=2.5 --frames 30 --quiet --out o/de/c.####.exr 2>>de.err
  ok=yes && [ $got -eq 0 ] && cmp -s o/de/f.0030.exr o/de/c.0030.exr || ok=no
  report locale-comma-decimals $ok $got de.err
fi

# An address-space limit (ulimit -v) too small for the threads' reservations: refused at once
# in words, not an abort, a crash or a hang at exit; a limit that holds the frame renders the
# same bytes.
limited() {
  id=$1 limit=$2 want=$3 word=$4
  rm -rf "o/$id" && mkdir -p "o/$id"
  timeout 120 sh -c "ulimit -v $limit && exec \"\$0\" \"\$@\"" "$cfx" render $shot --frames 30 \
    --out "o/$id/f.####.exr" >"$id.out" 2>"$id.err" </dev/null
  got=$?
  ok=yes
  [ $got -eq "$want" ] && grep -q -- "$word" "$id.err" && same "o/$id" || ok=no
  grep -q -i 'terminate\|abort\|segmentation\|bad_alloc\|std::' "$id.err" && ok=no
  report "$id" $ok $got "$id.err"
}
limited ulimit-v-300m 300000 1 "address-space limit (ulimit -v 300000, in KiB)"
limited ulimit-v-100m 100000 1 "raise it"
limited ulimit-v-1g 1048576 0 "wrote 1 frame"

echo "failures: $failures"
[ $failures -eq 0 ]
