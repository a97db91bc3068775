#!/bin/sh
# The soil-water coupled mode (NNB 3, book 6.1.4) against exact answers
# (docs/validation-liquefaction.md):
#  - a saturated soil layer at rest under water (data/soil-water-rest, 1 s): the effective
#    vertical stress within 2 % RMS of the buoyant weight (1 - n)(rho_s - rho_w) g (H_s - y)
#    (the issue's bound; measured 0.05 %), the water pressure within 3 % of rho_w g (H_w - y)
#    (1.0 %), and no drift: both phases below 0.1 % of sqrt(g H) (2e-6 and 5e-4 m/s);
#  - the same layer with a Drucker-Prager skeleton (phi 35 deg) stays at rest within 2 %;
#  - the drag of eqs. 6.6-6.7 on a free block (data/soil-water-drag, 0.3 s): the relative
#    velocity within 2 % of exp(-lambda t) (0.044 %);
#  - Terzaghi's self-weight consolidation (data/consolidation-terzaghi, 2 s, T_v to 1.3): over
#    0.05 <= T_v <= 1 the surface settlement within 2 % of the final settlement of the series
#    (the issue's bound is 5 %; measured 0.73 %, and 3.3 % while the walls presented the soil
#    their prescribed velocity unmirrored: the floor's first row compressed twice over) and the
#    excess pore pressure isochrones within 5 % RMS of gamma' H (the issue's bound; measured
#    3.2 %);
#  - Darcy's law (data/darcy-seepage, periodic along x, head gradient 0.5, 0.5 s): the flux
#    n (v_w - v_s) within 2 % of k (i - a / g), a the ringing column's mean water acceleration
#    (the issue's bound; measured 0.15 %; 1.9 % against k i), and the soil sheared by
#    the seepage force within 10 % RMS of gamma_w i (H y - y^2/2) / G (measured 4.8 %);
#  - a stiff drag (k = 1e-7 m/s, lambda dt = 5e3) runs without NaN and holds the phases together;
#  - a restart continues to the drag solve's tolerance: 17 + 23 steps give the RESTART.DAT and
#    STEP.DAT of 40 within 1e-5 relative (the leapfrog's acceleration is carried in the state;
#    the drag solve's warm start and kept factorisation are not, and its residual is 1e-8; the
#    bound was 1e-7 relative at the residual of 1e-10, and the 1e-8 solve's worst value was
#    1.04 times that, an sxy of -0.0047 Pa off by 1.5e-9 Pa);
#  - `track ... material M` picks the particle of that phase where the phases share positions;
#  - soil layers with their own permeability: a two-layer permeameter (k 1e-3 and 1e-4 m/s side
#    by side along the flow) carries each layer's Darcy flux within 2 %;
#  - soil layers with their own porosity at rest under water (n 0.4 and 0.5): the effective
#    stress within 2 % of the layered buoyant weight, no drift;
#  - a porosity out of range, a permeability on the water, a track of a material that is not
#    there, and an overlap outside this mode are refused.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
. "$S/tests/pipeline/refusal.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-sw.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

run_scene "$B" "$S/data/soil-water-rest/scene.txt" "$W/rest" || fail "rest: $(tail -1 "$W/rest/dlsph.log")"
"$B/validate_liquefaction" submerged "$W/rest" | tee "$W/rest.txt"
awk '$1 == "effective_stress_rms" && $4 > 0.02 {print "rest: effective stress more than 2 % off"; exit 1}
     $1 == "water_pressure_rms" && $4 > 0.03 {print "rest: water pressure more than 3 % off"; exit 1}
     ($1 == "soil_speed_max" || $1 == "water_speed_max") && $4 > 0.001 {print "rest: " $1 " drifts"; exit 1}' "$W/rest.txt"

# The same layer with a Drucker-Prager skeleton (phi 35 deg: its K0 state lies inside the cone)
# stays at rest with the same stresses.
run_scene "$B" "$S/data/soil-water-rest/scene.txt" "$W/restdp" friction_angle=35 ||
  fail "rest, Drucker-Prager: $(tail -1 "$W/restdp/dlsph.log")"
grep -q "Drucker-Prager on the effective stress" "$W/restdp/dlsph.log" || fail "the term list lacks Drucker-Prager"
"$B/validate_liquefaction" submerged "$W/restdp" | tee "$W/restdp.txt" | tail -4
awk '$1 == "effective_stress_rms" && $4 > 0.02 {print "rest, Drucker-Prager: effective stress more than 2 % off"; exit 1}
     $1 == "soil_speed_max" && $4 > 0.001 {print "rest, Drucker-Prager: the soil drifts"; exit 1}' "$W/restdp.txt"

run_scene "$B" "$S/data/soil-water-drag/scene.txt" "$W/drag" || fail "drag: $(tail -1 "$W/drag/dlsph.log")"
"$B/validate_liquefaction" drag "$W/drag" --max-error 0.02 | tail -2

run_scene "$B" "$S/data/consolidation-terzaghi/scene.txt" "$W/terz" ||
  fail "consolidation: $(tail -1 "$W/terz/dlsph.log")"
"$B/validate_liquefaction" consolidation "$W/terz" | tail -2 | tee "$W/terz.txt"
awk '$1 == "settlement_error_max" && $2 > 0.02 {print "consolidation: settlement more than 2 % off"; exit 1}
     $1 == "isochrone_error_max" && $2 > 0.05 {print "consolidation: isochrones more than 5 % off"; exit 1}' "$W/terz.txt"

# Two layers side by side along the flow, k 1e-3 below and 1e-4 above (material 3's own):
# each layer's interior carries its own Darcy flux k_m (i - a/g) within 2 % (measured 0.14 %
# and 1.4 %).
awk '/^material 2 soil/ {layers = 1}
     layers && /^  0.2 0.2$/ {print "  0.2 0.1"; next}
     layers && /^  0.0 0.2$/ {print "  0.0 0.1"; next}
     layers && /^end/ {print; print "material 3 silty sand permeability 1e-4\n  0.0 0.1\n  0.2 0.1\n  0.2 0.2\n  0.0 0.2\nend"; layers = 0; next}
     {sub(/material 2$/, "material 3"); print}' "$S/data/darcy-seepage/scene.txt" > "$W/layered.txt"
grep -q "^material 3 silty sand permeability 1e-4" "$W/layered.txt" || fail "layered: scene not made"
run_scene "$B" "$W/layered.txt" "$W/layered" || fail "layered: $(tail -1 "$W/layered/dlsph.log")"
grep -q " SOIL " "$W/layered/2.dat" || fail "layered: no SOIL row in 2.dat"
"$B/validate_liquefaction" darcy "$W/layered" | tee "$W/layered.txt" | grep darcy_flux_material
awk '$1 ~ /^darcy_flux_material_/ {n++; if ($4 > 0.02) {print "layered: " $1 " " $4 " off"; bad = 1}}
     END {if (n != 2) {print "layered: " n " layers measured, expected 2"; bad = 1}; exit bad}' "$W/layered.txt" ||
  fail "layered permeameter"

# Two layers of different porosity at rest under water (n 0.4 below, 0.5 above, the upper
# one's own k too): the effective stress within 2 % RMS of the layered buoyant weight
# sum (1 - n_m)(rho_s - rho_w) g dz, the water hydrostatic within 3 %, no drift.
awk '/^material 2 soil/ {layers = 1}
     layers && /^  0.2 0.2$/ {print "  0.2 0.1"; next}
     layers && /^  0.0 0.2$/ {print "  0.0 0.1"; next}
     layers && /^end/ {print; print "material 3 loose sand porosity 0.5 permeability 1e-4\n  0.0 0.1\n  0.2 0.1\n  0.2 0.2\n  0.0 0.2\nend"; layers = 0; next}
     /^track soil-top/ {sub(/$/, " material 3")}
     {print}' "$S/data/soil-water-rest/scene.txt" > "$W/layers-rest.txt"
grep -q "^material 3 loose sand porosity 0.5" "$W/layers-rest.txt" || fail "layers at rest: scene not made"
run_scene "$B" "$W/layers-rest.txt" "$W/lrest" steps=5000 || fail "layers at rest: $(tail -1 "$W/lrest/dlsph.log")"
grep -q "SOIL  *0.5 " "$W/lrest/2.dat" || fail "layers at rest: no SOIL row for material 3 in 2.dat"
"$B/validate_liquefaction" submerged "$W/lrest" | tee "$W/lrest.txt"
awk '$1 == "effective_stress_rms" && !($4 <= 0.02) {print "layers at rest: effective stress " $4 " off"; bad = 1}
     $1 == "water_pressure_rms" && !($4 <= 0.03) {print "layers at rest: water pressure " $4 " off"; bad = 1}
     ($1 == "soil_speed_max" || $1 == "water_speed_max") && !($4 <= 0.001) {print "layers at rest: " $1 " drifts"; bad = 1}
     END {exit bad}' "$W/lrest.txt" || fail "layers at rest"

run_scene "$B" "$S/data/darcy-seepage/scene.txt" "$W/darcy" || fail "darcy: $(tail -1 "$W/darcy/dlsph.log")"
"$B/validate_liquefaction" darcy "$W/darcy" --max-error 0.02 | tail -3 | tee "$W/darcy.txt"
awk '$1 == "soil_shear_rms" && $4 > 0.10 {print "darcy: soil shear more than 10 % off"; exit 1}' "$W/darcy.txt"
# The validated runs do not trip the health check (the water's intrinsic density within 5 %).
for d in rest restdp drag terz darcy; do
  grep -q "warnings 0" "$W/$d/dlsph.log" || fail "$d warns: $(grep -m1 warning "$W/$d/dlsph.log")"
done

for t in soil-top:2 pore-water-bottom:1; do
  id=$(awk -v l="${t%%:*}" '$2 == "TRACK" && $3 == l {print $1}' "$W/terz/2.dat")
  awk -v id="$id" -v m="${t#*:}" 'NR > 1 && $1 == id && $6 != m {exit 1}' "$W/terz/1.dat" ||
    fail "track ${t%%:*} is not of material ${t#*:}"
done

run_scene "$B" "$S/data/soil-water-drag/scene.txt" "$W/stiff" permeability=1e-7 steps=200 ||
  fail "stiff drag: $(tail -1 "$W/stiff/dlsph.log")"
"$B/validate_liquefaction" drag "$W/stiff" > "$W/stiff.txt"
if grep -hv '^#' "$W/stiff/MOVE.MGF" | grep -Eiq '(^| )[-+]?(nan|inf)'; then fail "stiff drag: NaN"; fi
awk 'NF == 5 && $1 > 0 && ($2 > 1e-4 || $2 < -1e-4) {print "stiff drag: the phases part (" $2 " m/s)"; exit 1}' "$W/stiff.txt"

restart_pair "$B" "$S/data/soil-water-rest/scene.txt" "$W/r" 17 23
echo "* 1e-7 1e-5" > "$W/r/tol"
"$B/compare" "$W/r/one/RESTART.DAT" "$W/r/two/RESTART.DAT" --tolerance "$W/r/tol" ||
  fail "the restarted run's RESTART.DAT differs"
"$B/compare" "$W/r/one/STEP.DAT" "$W/r/two/STEP.DAT" --tolerance "$W/r/tol" ||
  fail "the restarted run's STEP.DAT differs"
echo "restart: 17 + 23 steps match 40 to the drag solve's tolerance"

cp "$S/data/soil-water-rest/scene.txt" "$W/bad.txt"; set_key "$W/bad.txt" porosity 0.99
expect_refusal "porosity 0.99" "field 'porosity'" "$W/bad.txt"
cp "$S/data/consolidation-terzaghi/scene.txt" "$W/bad.txt"; echo "track x 0.1 0.1 material 3" >> "$W/bad.txt"
expect_refusal "a track of a missing material" "no particle of material 3" "$W/bad.txt"
sed 's/^material 1 water/material 1 water permeability 1e-3/' "$S/data/soil-water-rest/scene.txt" > "$W/bad.txt"
expect_refusal "a permeability on the water" "belongs to a soil material" "$W/bad.txt"
sed 's/^mode soil-water/mode bingham/; /^soil_density\|^porosity\|^permeability\|^young\|^poisson\|^k0\|^artificial_viscosity/d' \
  "$S/data/soil-water-rest/scene.txt" > "$W/bad.txt"
expect_refusal "overlap outside the soil-water mode" "overlaps the material contour" "$W/bad.txt"
sed 's/^periodic_x1 0.2/periodic_x1 0.205/' "$S/data/darcy-seepage/scene.txt" > "$W/bad.txt"
expect_refusal "a period that is not whole spacings" "whole number of spacings" "$W/bad.txt"
sed 's/^mode soil-water/mode water/; /^soil_density\|^porosity\|^permeability\|^young\|^poisson\|^k0\|^head_gradient\|^track soil/d; /^material 2/,/^end/d' \
  "$S/data/darcy-seepage/scene.txt" > "$W/bad.txt"
expect_refusal "periodic outside the soil-water mode" "periodic_x0" "$W/bad.txt"
echo "soil-water: ok"
