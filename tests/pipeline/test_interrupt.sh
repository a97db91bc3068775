#!/bin/sh
# SIGINT and SIGTERM end a run cleanly (sph/run/interrupt.h): at the end of the step in progress
# dlsph writes that step's frame, closes MOVE.MGF and STEP.DAT with a note naming the signal
# and the step, writes RESTART.DAT for that step, leaves no temporary file, and exits with the
# shell's status of the signal (130, 143). Resumed from RESTART.DAT for the remaining steps, the
# run appends to its MOVE.MGF and STEP.DAT and ends with the state and the tables of an
# unbroken run: the same frames, numbered the same, and byte-identical data lines.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-interrupt.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for d in whole cut term; do
  "$B/discretize" "$S/data/dambreak/scene.txt" -o "$W/$d" 2>/dev/null
  "$B/fc" -C "$W/$d" 2>/dev/null
done
total=3000
"$B/dlsph" -C "$W/whole" -q --steps $total --dt 1e-4
interrupt() {  # DIR SIGNAL STATUS
  "$B/dlsph" -C "$1" -q --steps $total --dt 1e-4 2>"$1/log" &
  pid=$!
  sleep 1
  kill -"$2" $pid
  st=0; wait $pid || st=$?
  [ "$st" = "$3" ] || fail "$2: exit status $st, expected $3 ($(cat "$1/log"))"
  grep -q "interrupted at step" "$1/log" || fail "$2: no message on stderr"
  for f in MOVE.MGF STEP.DAT; do
    tail -1 "$1/$f" | grep -q "^# run stopped: interrupted by SIG$2 at step" || fail "$2: $f does not end with the note"
  done
  n=$(sed -n 's/^# state: step \([0-9]*\) .*/\1/p' "$1/RESTART.DAT")
  last=$(grep '^# frame' "$1/MOVE.MGF" | tail -1 | awk '{print $5}')
  [ -n "$n" ] && [ "$n" = "$last" ] || fail "$2: RESTART.DAT step $n, last frame at step $last"
  [ "$n" -lt $total ] || fail "$2: the run was not interrupted"
  ls -a "$1" | grep -q '\.tmp\.' && fail "$2: temporary file left behind"
  echo "$2: stopped at step $n of $total"
}
interrupt "$W/cut" INT 130
interrupt "$W/term" TERM 143
n=$(sed -n 's/^# state: step \([0-9]*\) .*/\1/p' "$W/cut/RESTART.DAT")
mv "$W/cut/RESTART.DAT" "$W/cut/CUT.DAT"
"$B/dlsph" -C "$W/cut" -q --restart CUT.DAT --steps $((total - n)) --dt 1e-4
head -2 "$W/cut/RESTART.DAT" | grep -q "state: step $total " || fail "the resumed run did not end at step $total"
printf '* 1e-9 0\nvx 1e-7 0\nvy 1e-7 0\np 1e-3 1e-6\nrho 1e-6 0\n' > "$W/tol"
"$B/compare" "$W/whole/RESTART.DAT" "$W/cut/RESTART.DAT" --tolerance "$W/tol"
for f in MOVE.MGF STEP.DAT; do
  # Every line but the command line of the run that made it.
  grep -v '^# dlsph (' "$W/whole/$f" > "$W/a"; grep -v '^# dlsph (' "$W/cut/$f" > "$W/b"
  cmp -s "$W/a" "$W/b" || fail "$f of the interrupted and resumed run differs from the unbroken one: $(diff "$W/a" "$W/b" | head -4)"
done
echo "MOVE.MGF ($(grep -c '^# frame' "$W/cut/MOVE.MGF") frames) and STEP.DAT equal the unbroken run's"
echo "interrupt: ok"
