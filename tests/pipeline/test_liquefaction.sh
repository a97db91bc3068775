#!/bin/sh
# The container loading of the liquefied-soil scenes (book 6.2.1 shaking, 6.3 tilt) against the
# lubrication solution of the same box (analysis/thin_film.h; docs/validation-liquefaction.md),
# on Hamada's box (data/shaking-table-hamada) at 4 cm:
#  - tilted by 4.2 % for the book's 11 s: the surface within 5 % (RMS over the run, away from
#    the end walls, relative to the levelled subsidence tan(theta) L / 2; measured 2.4 %), the
#    subsidence a layer depth from the upstream wall within 5 % (0.6 %), the top measuring
#    point's peak speed within 10 % (4.1 %);
#  - shaken at 3 m/s2, 0.5 Hz for 4 s without tilt: the surface within 30 % of the reference's
#    largest excursion (measured 14 %: the no-slip end walls the reference lacks) and the top
#    point's peak speed within 10 % (4.5 %); a sign or phase error of the base acceleration
#    would put the surface 100-200 % off;
#  - the same shaking given as a recorded base acceleration (shake_record, a table of the sine
#    every 1 ms, in g with scale 9.81): the run matches the sine's to the compare tolerance
#    (linear interpolation is 1e-6 off the sine), and the lubrication measures agree;
#  - tilt and shaking values out of range, a record whose times do not increase, and a record
#    beside a sine are refused with the field (and the record's line).
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
. "$S/tests/pipeline/refusal.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-liq.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
SC="$S/data/shaking-table-hamada/scene.txt"

run_scene "$B" "$SC" "$W/tilt" spacing=0.04 || fail "tilt: $(tail -1 "$W/tilt/dlsph.log")"
grep -q "tilt 2.4048 deg" "$W/tilt/dlsph.log" || fail "the term list does not show the tilt"
"$B/validate_liquefaction" tilted-layer "$W/tilt" | tee "$W/tilt.txt"
awk '$1 == "profile_rms_mean" && $4 > 0.05 {print "tilt: surface more than 5 % off"; exit 1}
     $1 == "subsidence_one_depth_in" && $4 > 0.05 {print "tilt: subsidence more than 5 % off"; exit 1}
     $1 == "peak_speed_point1" && $4 > 0.10 {print "tilt: peak speed more than 10 % off"; exit 1}' "$W/tilt.txt"

run_scene "$B" "$SC" "$W/shake" spacing=0.04 tilt=0 shake_amplitude=3.0 shake_frequency=0.5 \
  steps=2000 || fail "shake: $(tail -1 "$W/shake/dlsph.log")"
"$B/validate_liquefaction" tilted-layer "$W/shake" | tee "$W/shake.txt"
awk '$1 == "profile_rms_mean" && $4 > 0.30 {print "shake: surface more than 30 % off"; exit 1}
     $1 == "peak_speed_point1" && $4 > 0.10 {print "shake: peak speed more than 10 % off"; exit 1}' "$W/shake.txt"

# The sine as a record in g, every 1 ms over the 4 s.
mkdir -p "$W/record"
awk 'BEGIN {pi = atan2(0, -1); print "# t [s]  a [g]: 3 m/s2 at 0.5 Hz"
            for (k = 0; k <= 4000; k++) {t = k / 1000; printf "%.3f %.12g\n", t, 3.0 / 9.81 * sin(2 * pi * 0.5 * t)}}' \
  > "$W/record/shake.txt"
run_scene "$B" "$SC" "$W/record" spacing=0.04 tilt=0 "shake_record=shake.txt scale 9.81" steps=2000 ||
  fail "record: $(tail -1 "$W/record/dlsph.log")"
grep -q "recorded base acceleration along x, 4001 rows" "$W/record/dlsph.log" ||
  fail "the term list does not show the record"
echo "* 1e-6 1e-4" > "$W/tol"
"$B/compare" "$W/shake/MOVE.MGF" "$W/record/MOVE.MGF" --tolerance "$W/tol" ||
  fail "the recorded shaking differs from the sine"
"$B/validate_liquefaction" tilted-layer "$W/record" | tee "$W/record.txt" | tail -2
paste "$W/shake.txt" "$W/record.txt" | awk '$1 == "profile_rms_mean" {d = $4 - $8; if (d < 0) d = -d; if (d > 1e-3) {print "record: surface error differs"; exit 1}}'

cp "$SC" "$W/bad.txt"; set_key "$W/bad.txt" tilt 50
expect_refusal "tilt 50 deg" "field 'tilt'" "$W/bad.txt"
cp "$SC" "$W/bad.txt"; set_key "$W/bad.txt" shake_amplitude 2; set_key "$W/bad.txt" shake_frequency 0
expect_refusal "shaking at 0 Hz" "field 'shake_frequency'" "$W/bad.txt"
printf '0 0\n0.5 1\n0.5 2\n' > "$W/rec.txt"
cp "$SC" "$W/bad.txt"; echo "shake_record rec.txt" >> "$W/bad.txt"
expect_refusal "a record whose times repeat" "rec.txt:3: field 't'" "$W/bad.txt"
printf '0 0\n0.5 1\n' > "$W/rec.txt"
cp "$SC" "$W/bad.txt"; echo "shake_record rec.txt" >> "$W/bad.txt"; set_key "$W/bad.txt" shake_amplitude 2
expect_refusal "a record beside a sine" "field 'shake_amplitude'" "$W/bad.txt"
echo "liquefaction loading: ok"
