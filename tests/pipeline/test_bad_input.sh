#!/bin/sh
# Bad input through the tools: a clear message naming the file, line and field, a non-zero
# exit, and no damaged output (the previous file stays as it was, no temporary file is left).
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-bad.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# expect_error CODE PATTERN CMD...: CMD must exit with CODE and print PATTERN on stderr
expect_error() {
  code=$1; pattern=$2; shift 2
  set +e; "$@" 2>"$W/err" >/dev/null; rc=$?; set -e
  [ "$rc" = "$code" ] || fail "'$*' exited $rc, expected $code: $(cat "$W/err")"
  grep -q -- "$pattern" "$W/err" || fail "'$*': message lacks '$pattern': $(cat "$W/err")"
}
"$B/discretize" "$S/data/dambreak/scene.txt" -o "$W" 2>/dev/null
"$B/fc" -C "$W" 2>/dev/null
cp "$W/FC.DAT" "$W/FC.good"
cp "$W/1.dat" "$W/1.good"; cp "$W/2.dat" "$W/2.good"

# Options: every problem at once, exit 2.
expect_error 2 "unknown option --bogus" "$B/dlsph" -C "$W" --bogus --steps abc
grep -q "steps: 'abc' is not an integer" "$W/err" || fail "second bad option not reported"

# 1.dat: NaN coordinate, negative material, a missing field.
sed '5s/^\([0-9]*\) [^ ]*/\1 nan/' "$W/1.good" > "$W/1.dat"
expect_error 1 "1.dat:5: field 'x'" "$B/fc" -C "$W"
cmp -s "$W/FC.DAT" "$W/FC.good" || fail "FC.DAT changed after a failed fc"
sed '7s/ 1 0 0 0 0 0$/ -2 0 0 0 0 0/' "$W/1.good" > "$W/1.dat"
expect_error 1 "1.dat:7: field 'pmat'" "$B/fc" -C "$W"
sed '9s/ [^ ]*$//' "$W/1.good" > "$W/1.dat"
expect_error 1 "1.dat:9" "$B/fc" -C "$W"
cp "$W/1.good" "$W/1.dat"

# 2.dat: negative density, an unknown name, a field of another mode, a wrong count.
sed 's/^1000 *RHO/-1000 RHO/' "$W/2.good" > "$W/2.dat"
expect_error 1 "RHO" "$B/fc" -C "$W"
sed 's/^\(0.0005 *\)DT/\1DTT/' "$W/2.good" > "$W/2.dat"
expect_error 1 "2.dat:10: field 'DTT': unknown parameter name" "$B/fc" -C "$W"
sed 's/^\(0.0017 *ETA.*\)$/\1\n1e5 E Young/' "$W/2.good" > "$W/2.dat"
expect_error 1 "field 'E': does not apply to mode" "$B/fc" -C "$W"
sed 's/^1538 *N/1539 N/' "$W/2.good" > "$W/2.dat"
expect_error 1 "particle count" "$B/fc" -C "$W"
cp "$W/2.good" "$W/2.dat"
cmp -s "$W/FC.DAT" "$W/FC.good" || fail "FC.DAT changed after a failed fc"

# FC.DAT: a NaN density reaches dlsph: stopped before any output is written.
awk 'NR==10 && !/^#/ {$15="nan"} {print}' "$W/FC.good" > "$W/FC.DAT"
expect_error 1 "FC.DAT:10: field 'rho'" "$B/dlsph" -C "$W" -q
[ ! -e "$W/MOVE.MGF" ] || fail "MOVE.MGF written from a bad state"

# Scene: a contour crossing itself, an unknown keyword.
printf 'mode water\ndensity 1000\nsteps 1\ndt 1e-3\nspacing 0.01\nmaterial 1\n0 0\n1 1\n1 0\n0 1\nend\n' > "$W/cross.txt"
expect_error 1 "cross.txt:6: field 'material': contour crosses itself" "$B/discretize" "$W/cross.txt" -o "$W/x"
printf 'mode water\ndensity 1000\nsteps 1\ndt 1e-3\nspacing 0.01\nwobble 3\n' > "$W/kw.txt"
expect_error 1 "kw.txt:6: field 'wobble': unknown scene keyword" "$B/discretize" "$W/kw.txt" -o "$W/x"

# Non-physical values where they are first read (issue "a run that refuses wrong answers"):
# a speed of 1e300 m/s in 1.dat (it used to run on with dt -1e-22), the same in FC.DAT, a
# negative density and a smoothing length below the spacing in the scene (discretize used to
# write them into 2.dat), each naming the file, line and field, with nothing written.
cp "$W/FC.good" "$W/FC.DAT"
sed '6s/^\([0-9]* [^ ]* [^ ]*\) 0 /\1 1e300 /' "$W/1.good" > "$W/1.dat"
expect_error 1 "1.dat:6: field 'vx vy': particle 4 moves at 1e+300 m/s" "$B/fc" -C "$W"
cmp -s "$W/FC.DAT" "$W/FC.good" || fail "FC.DAT changed after a failed fc"
cp "$W/1.good" "$W/1.dat"
awk 'NR==10 && !/^#/ {$8="1e300"} {print}' "$W/FC.good" > "$W/FC.DAT"
expect_error 1 "FC.DAT:10: field 'vx vy'" "$B/dlsph" -C "$W" -q
[ ! -e "$W/MOVE.MGF" ] || fail "MOVE.MGF written from a state with a 1e300 m/s particle"
cp "$W/FC.good" "$W/FC.DAT"
printf 'mode water\ndensity -1000\nsteps 1\ndt 1e-3\nspacing 0.01\nmaterial 1\n0 0\n1 0\n1 1\n0 1\nend\n' > "$W/neg.txt"
expect_error 1 "neg.txt:2: field 'density': density must be positive" "$B/discretize" "$W/neg.txt" -o "$W/neg"
[ ! -e "$W/neg/2.dat" ] || fail "discretize wrote a 2.dat with a negative density"
printf 'mode water\ndensity 1000\nsteps 1\ndt 1e-3\nspacing 0.01\nsmoothing_ratio 0.1\nmaterial 1\n0 0\n1 0\n1 1\n0 1\nend\n' > "$W/h.txt"
expect_error 1 "h.txt:6: field 'smoothing_ratio': smoothing length .* is below the spacing" "$B/discretize" "$W/h.txt" -o "$W/h"

# One message per bad option: '1e3' is not an integer, and nothing else about --steps.
expect_error 2 "steps: '1e3' is not an integer" "$B/dlsph" -C "$W" --steps 1e3
grep -q "must not be negative" "$W/err" && fail "a second, wrong message for --steps 1e3"
# The plot tools refuse a pipe (they used to draw empty frames and report success).
cp "$S/reference/dambreak/STEP.DAT" "$W/STEP.copy"
set +e; cat "$W/STEP.copy" | "$B/plotstep" /dev/stdin --script-only 2>"$W/err" >/dev/null; rc=$?; set -e
[ "$rc" = 2 ] && grep -q "not a regular file" "$W/err" || fail "plotstep took a pipe: $rc $(cat "$W/err")"
set +e; cat "$S/reference/dambreak/MOVE.MGF" | "$B/plotmove" /dev/stdin --script-only -o "$W/fr" 2>"$W/err" >/dev/null; rc=$?; set -e
[ "$rc" = 2 ] && grep -q "not a regular file" "$W/err" || fail "plotmove took a pipe: $rc $(cat "$W/err")"

# validate: an n^2 without stored data is refused rather than compared with the n^2 = 2 series.
expect_error 2 "only the n^2 = 2 series" "$B/validate" martin-moyce "$W" --n2 1

ls -a "$W" | grep -q '\.tmp\.' && fail "temporary file left behind"
echo "bad input: ok"
