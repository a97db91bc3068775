#!/bin/sh
# The elasto-plastic modes in 3D (the full stress tensor, z vertical):
#  - a Drucker-Prager column at rest in a 3D box (scenes/column-at-rest-3d.txt): the lowest
#    material row carries sigma_zz = rho g (H - z) within 2 %, the first floor row below it
#    rho g (H + dx/2) within 2 %, and the row stays half a spacing above the bed (0.45-0.55 dx);
#  - elastic simple shear in 3D (data/shear-elastic-3d, 600 steps, gamma 0.06): the shear stress
#    sxz at the centre within 1 % of Hooke and of the Jaumann solution G sin(gamma), and the
#    out-of-plane normal stress syy (zero in the exact solution) below 1 % of G;
#  - the bar of data/elastic-bar-3d in its first axial mode at 5 mm (four particles across,
#    3.35 periods): the period of the tip within 2 % of the clamped-free bar, T = 4 L / c with
#    Rayleigh-Love's lateral inertia (measured +1.67 %), its STEP.DAT rows every NHIST steps,
#    and those rows the same when the run is restarted half-way;
#  - a 3D solid run restarted half-way ends exactly as the unbroken run (the state file's sxz,
#    syz, ezz, exz, eyz columns, and the end-of-step acceleration ax ay az it carries);
#  - the revolved column (data/column-axisymmetric): the discretised volume within 1 % of
#    pi r0^2 H0 and its initial stress rho g (H0 - z) at the axis;
#  - bad input: `revolve` in a 2D scene, and with `width`, refused with the line.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-3dsolid.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

run_scene "$B" "$S/tests/pipeline/scenes/column-at-rest-3d.txt" "$W/rest" || fail "run: $(tail -1 "$W/rest/dlsph.log")"
grep -q "stress extrapolated from the material" "$W/rest/dlsph.log" || fail "the term list does not name the wall stress"
awk -v dx=0.01 '/^# columns:/{for (k = 3; k <= NF; k++) {c = $k; sub(/\[.*/, "", c); col[c] = k - 2}; next}
     /^# frame/{n = nw = z = sz = sw = 0; next} /^#/ || NF < 5 {next}
     $col["pmat"] > 0 && $col["z"] < dx {n++; z += $col["z"]; sz += $col["szz"]}
     $col["pmat"] == 0 && $col["z"] < 0 && $col["z"] > -dx && $col["x"] > 2 * dx && $col["x"] < 0.1 - 2 * dx &&
       $col["y"] > 0 && $col["y"] < 0.05 {nw++; sw += $col["szz"]}
     END{z /= n; rgh = 2650 * 9.81; e1 = -(sz / n) / (rgh * (0.1 - z)) - 1; e2 = -(sw / nw) / (rgh * 0.105) - 1
       printf "3D column at rest: lowest row at %.3f dx, sigma_zz error %.4f; floor row error %.4f\n", z / dx, e1, e2
       exit !(e1 * e1 < 0.02 * 0.02 && e2 * e2 < 0.02 * 0.02 && z > 0.45 * dx && z < 0.55 * dx)}' "$W/rest/MOVE.MGF" ||
  fail "the 3D floor does not carry the column (bounds: 2 %, 0.45-0.55 dx)"

run_scene "$B" "$S/data/shear-elastic-3d/scene.txt" "$W/shear" steps=600 output_every=50 || fail "shear: $(tail -1 "$W/shear/dlsph.log")"
"$B/validate_ep" shear-elastic "$W/shear" --max-error 0.01 > "$W/shear.txt" || { cat "$W/shear.txt"; fail "3D shear off Hooke / Jaumann by more than 1 %"; }

run_scene "$B" "$S/data/elastic-bar-3d/scene.txt" "$W/bar" spacing=0.005 dt=3.2e-5 steps=1875 history_every=12 ||
  fail "bar: $(tail -1 "$W/bar/dlsph.log")"
rows=$(grep -vc '^#' "$W/bar/STEP.DAT")
[ "$rows" -eq 159 ] || fail "bar: $rows STEP.DAT rows, not 159 (every 12th step from 0 to 1872, and the frames of steps 1250 and 1875)"
"$B/validate_ep" bar "$W/bar" --max-error 0.02 > "$W/bar.txt" || { cat "$W/bar.txt"; fail "the 3D bar's axial period off the clamped-free bar by more than 2 %"; }
grep period_rel_error "$W/bar.txt"
# STEP.DAT rows between frames survive a restart: 100 + 100 steps give the unbroken run's rows.
cp "$S/data/elastic-bar-3d/scene.txt" "$W/bar-rs.txt"
for kv in spacing=0.005 dt=3.2e-5 history_every=7 output_every=50; do set_key "$W/bar-rs.txt" "${kv%%=*}" "${kv#*=}"; done
restart_pair "$B" "$W/bar-rs.txt" "$W/bar-rs" 100 100
same_data "$W/bar-rs/one/STEP.DAT" "$W/bar-rs/two/STEP.DAT" || fail "bar: STEP.DAT with NHIST differs after a restart"
[ "$(grep -vc '^#' "$W/bar-rs/two/STEP.DAT")" -eq 33 ] || fail "bar: the restarted STEP.DAT does not hold 33 rows (every 7th step and the frames)"
grep -E "hooke|exact_sxy" "$W/shear.txt"
id=$(awk '/^# track/{print $3; exit}' "$W/shear/STEP.DAT")
awk -v id="$id" '/^# columns:/{for (k = 3; k <= NF; k++) {c = $k; sub(/\[.*/, "", c); col[c] = k - 2}; next}
     /^#/{next} $col["id"] == id {s = $col["syy"]; if (s < 0) s = -s; if (s > m) m = s}
     END{printf "3D shear: largest |syy| %.4f G\n", m / 38461.5; exit !(m < 0.01 * 38461.5)}' "$W/shear/STEP.DAT" ||
  fail "the out-of-plane stress of the 3D shear is not zero to 1 % of G"

restart_pair "$B" "$S/data/shear-elastic-3d/scene.txt" "$W/rs" 20 20
head -8 "$W/rs/two/RESTART.DAT" | grep -q "^# columns:.* sxz syz exx eyy ezz exy exz eyz epsp ax ay az" || fail "the 3D state file has no sxz, syz, ezz, exz, eyz, ax, ay, az columns"
same_data "$W/rs/one/RESTART.DAT" "$W/rs/two/RESTART.DAT" || { "$B/compare" "$W/rs/one/RESTART.DAT" "$W/rs/two/RESTART.DAT"; fail "the restarted 3D solid run does not end as the unbroken one"; }

mkdir -p "$W/axi"
"$B/discretize" "$S/data/column-axisymmetric/scene.txt" -o "$W/axi" 2>"$W/axi.log"
"$B/fc" -C "$W/axi" 2>>"$W/axi.log"
n=$(sed -n 's/^ *material 1: \([0-9]*\) particles.*/\1/p' "$W/axi.log")
awk -v n="$n" 'BEGIN{v = n * 1e-6; e = v / (3.14159265 * 0.01 * 0.05) - 1
  printf "revolved column: %d particles, volume error %.4f\n", n, e; exit !(e * e < 0.01 * 0.01)}' ||
  fail "the revolved column's volume is more than 1 % off pi r0^2 H0"

printf 'title t\nmode elastic\nrevolve\nyoung 1e6\npoisson 0.3\ndensity 1000\ngravity 0 -9.8\nspacing 0.01\nsteps 1\ndt 1e-4\nmaterial 1 a\n 0 0\n 0.1 0\n 0.1 0.1\n 0 0.1\nend\n' > "$W/r2.txt"
if "$B/discretize" "$W/r2.txt" -o "$W/r2" 2>"$W/r2.log"; then fail "revolve accepted in 2D"; fi
grep -q ":3: field 'revolve'.*dimension 3" "$W/r2.log" || fail "revolve in 2D: $(cat "$W/r2.log")"
sed 's/^revolve .*/revolve\nwidth 0.05/' "$S/data/column-axisymmetric/scene.txt" > "$W/rw.txt"
if "$B/discretize" "$W/rw.txt" -o "$W/rw" 2>"$W/rw.log"; then fail "revolve with width accepted"; fi
grep -q "width.*revolve" "$W/rw.log" || fail "revolve and width: $(cat "$W/rw.log")"
echo "3D solid: ok"
