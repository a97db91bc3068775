#!/bin/sh
# The runout of a landslide section against the spacing (docs/validation-terrain.md, "The
# runout and the bed"): the 2D sections of data/landslide-donghekou and
# data/landslide-tangjiashan on a Coulomb bed (wall_friction 30 and 20 deg, below their slopes)
# at 20 m and 10 m come to rest, and the front and rear travel at 10 m lie within 5 % of those
# at 20 m for Donghekou (measured -1.8 / -1.9 %) and within 8 % for Tangjiashan (+6.5 / +6.4 %;
# +3.0 / +6.4 % with the viscous step split V P V before 2026-12-25), whose section at 5 m then
# lies within 5 % of the one at 10 m (-3.8 / -1.7 %; at 5 m the two splits agree within 1.1 %).
# Wangjiayan's section (delta 20 deg) at 10 and 5 m: the front and rear within 3 %. On the book's no-slip bed the same sections shorten by a quarter
# from 20 to 10 m (Donghekou front 323 -> 243 m), which is why a runout is quoted with its bed.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-runout-spacing.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

run() {   # run NAME SCENE DX DELTA -> $W/NAME
  d=$W/$1
  mkdir -p "$d"
  sed -e "s/^spacing .*/spacing $3/" "$2" > "$d/scene.txt"
  printf 'wall_friction %s\n' "$4" >> "$d/scene.txt"
  cp "$(dirname "$2")"/*.asc "$d/"
  "$B/discretize" "$d/scene.txt" -o "$d" 2>/dev/null || fail "$1: discretize"
  "$B/fc" -C "$d" 2>/dev/null
  "$B/dlsph" -C "$d" 2>"$d/log" || { tail -n 3 "$d/log"; fail "$1: dlsph"; }
  grep -q "at rest at step" "$d/log" || fail "$1: the run did not come to rest"
  "$B/runout" -C "$d" --no-plots > "$d/runout.txt"
}
value() { awk -v k="$2" '$1 == k { print $2 }' "$W/$1/runout.txt"; }
compare() {   # compare A B KEY BOUND
  a=$(value "$1" "$3"); b=$(value "$2" "$3")
  awk -v a="$a" -v b="$b" -v k="$3" -v m="$4" -v n="$1 -> $2" 'BEGIN {
    d = b / a - 1; printf "%s %s: %.1f -> %.1f m (%+.1f %%, bound %g %%)\n", n, k, a, b, 100 * d, 100 * m
    exit !(d <= m && d >= -m) }' || fail "$1 -> $2: $3 changes beyond the bound"
}

for dx in 20 10; do
  run dhk$dx "$S/data/landslide-donghekou/section.txt" $dx 30
  run tjs$dx "$S/data/landslide-tangjiashan/section.txt" $dx 20
done
run tjs5 "$S/data/landslide-tangjiashan/section.txt" 5 20
compare dhk20 dhk10 front_travel_m 0.05
compare dhk20 dhk10 rear_travel_m 0.05
compare tjs20 tjs10 front_travel_m 0.08
compare tjs20 tjs10 rear_travel_m 0.08
compare tjs10 tjs5 front_travel_m 0.05
compare tjs10 tjs5 rear_travel_m 0.05
for dx in 10 5; do run wjy$dx "$S/data/landslide-wangjiayan/section.txt" $dx 20; done
compare wjy10 wjy5 front_travel_m 0.03
compare wjy10 wjy5 rear_travel_m 0.03
echo "PASS: the sections' runout on a Coulomb bed holds from 20 to 10 m (and 5 m)"
