#!/bin/sh
# The energy line (data/energy-line, docs/validation-terrain.md): a block slides from rest down
# a 15 deg slope onto a flat, Coulomb bed friction 10 deg, `viscous_form central`. Its centre of
# mass (RUNOUT.DAT; least-squares parabolas over the frames on the slope and on the flat):
#  - rigid (c = 100 kPa): accelerates on the slope at g (sin 15 - cos 15 tan 10) within 5 %
#    (measured -4.1 %), decelerates on the flat at g tan 10 within 10 % (+4.2 %), and its reach
#    lies within 10 % of the energy line H / tan 10 (the bound; measured -7.0 %) and
#    within 7 % of the point mass that keeps cos^2 15 of its kinetic energy at the toe (-4.8 %);
#  - frictional (c = 0, phi = 40 deg): slope and flat within 5 % (+4.0 %, -2.4 %), reach within
#    12 % of the line (-7.5 %: the mass also loses energy inside itself at the toe) and within
#    10 % of the point mass with the toe loss (-5.3 %);
#  - in 3D (data/energy-line-3d: the rigid block over the profile extruded 0.2 m across y, 2 cm,
#    `viscous_form central`): the bounds of the 2D rigid block, slope 5 % (measured +2.0 %),
#    flat 10 % (-3.8 %), line 10 % (-3.6 %), point mass with the toe loss 7 % (-1.3 %).
#  (Measured with the implicit viscous step after the projection, 2026-12-25.)
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-energy-line.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# check NAME DIR SLOPE_BOUND FLAT_BOUND LINE_BOUND KINK_BOUND [TOE_X]
check() {
  awk -v name="$1" -v bs="$3" -v bf="$4" -v bl="$5" -v bk="$6" -v th=15 -v de=10 -v toe="${7:-2.0526}" '
    FNR == NR { if ($1 == "com_drop_m") H = $2; if ($1 == "com_travel_m") L = $2; next }
    /^#/ { next }
    { t = $1; x = $12; rear = $6; front = $2; ms = $10
      if (front < toe - 0.05 && t > 0.05) { n1++; a1 += 1; b1 += t; c1 += t*t; d1 += t*t*t; e1 += t*t*t*t; f1 += x; g1 += x*t; h1 += x*t*t }
      if (rear > toe + 0.08 && ms > 0.2) { n2++; a2 += 1; b2 += t; c2 += t*t; d2 += t*t*t; e2 += t*t*t*t; f2 += x; g2 += x*t; h2 += x*t*t } }
    function quad(a, b, c, d, e, f, g, h,   det) {  # x = p + q t + r t^2: returns r
      det = a*(c*e - d*d) - b*(b*e - d*c) + c*(b*d - c*c)
      return (a*(c*h - g*d) - b*(b*h - g*c) + f*(b*d - c*c)) / det }
    function out(e, b) { return e > b || e < -b }
    END {
      if (n1 < 5 || n2 < 5) { printf "%s: too few frames on the slope (%d) or the flat (%d)\n", name, n1, n2; exit 1 }
      pi = atan2(0, -1); t = th*pi/180; m = sin(de*pi/180)/cos(de*pi/180)
      slope = 2*quad(a1,b1,c1,d1,e1,f1,g1,h1)/cos(t); want1 = 9.81*(sin(t) - cos(t)*m)
      flat = -2*quad(a2,b2,c2,d2,e2,f2,g2,h2); want2 = 9.81*m
      line = H/m; d1 = H/(sin(t)/cos(t)); kink = d1 + cos(t)^2*(H - m*d1)/m
      e1 = (slope - want1)/want1; e2 = (flat - want2)/want2; e3 = (L - line)/line; e4 = (L - kink)/kink
      printf "%s: slope %.4g m/s2 (%+.1f %%), flat %.4g m/s2 (%+.1f %%); centre of mass drop %.4g m, reach %.4g m: energy line %.4g m (%+.1f %%), point mass with the toe loss %.4g m (%+.1f %%)\n", name, slope, 100*e1, flat, 100*e2, H, L, line, 100*e3, kink, 100*e4
      exit out(e1, bs) || out(e2, bf) || out(e3, bl) || out(e4, bk) }' "$2/summary.txt" "$2/RUNOUT.DAT"
}

run() {  # run SCENE DIR
  "$B/discretize" "$1" -o "$2" 2>/dev/null
  "$B/fc" -C "$2" 2>/dev/null
  "$B/dlsph" -C "$2" 2>"$2/log"
  grep -q "at rest at step" "$2/log" || fail "$2: the run did not end at rest (KESTOP)"
  "$B/runout" -C "$2" --no-plots > "$2/summary.txt"
}

run "$S/data/energy-line/scene.txt" "$W/rigid"
check rigid "$W/rigid" 0.05 0.10 0.10 0.07 || fail "the rigid block against the energy line"

sed 's/^cohesion 1e5.*/cohesion 0/; s/^friction_angle 0/friction_angle 40/' "$S/data/energy-line/scene.txt" > "$W/frictional.txt"
run "$W/frictional.txt" "$W/frictional"
check frictional "$W/frictional" 0.05 0.05 0.12 0.10 || fail "the frictional block against the energy line"
# 3D: the local frame's origin is the terrain grid's west edge, map x = -0.11 m, so the toe
# stands at local x = 2.0526 + 0.11.
run "$S/data/energy-line-3d/scene.txt" "$W/rigid3"
check rigid3 "$W/rigid3" 0.05 0.10 0.10 0.07 2.1626 || fail "the 3D rigid block against the energy line"
echo "test_energy_line: ok"
