#!/bin/sh
# The liquefied-soil validations (docs/validation-liquefaction.md), called by bench/validate.sh.
set -eu
B=$1; OUT=$2; V=${3:-/dev/null}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$ROOT/bench/common.sh"
for s in shaking-table-hamada liquefied-block; do ensure_run "$B" "$OUT" $s; done
echo "== shaking-table-hamada: the tilted layer against its lubrication solution (surface RMS"
echo "   over the run / levelled subsidence), and the book's Tables 6.4, 6.5 (reported)"
check_case "$V" shaking-table-hamada 0.05 "$B/validate_liquefaction" tilted-layer \
  "$OUT/shaking-table-hamada" --hamada
echo "== liquefied-block: kinetic energy history (book 6.2.2: flow significant for 3 s, at rest by 6 s)"
check_case "$V" liquefied-block - "$B/validate_soil" rest "$OUT/liquefied-block"
for s in soil-water-rest soil-water-drag consolidation-terzaghi darcy-seepage liquefied-block-coupled embankment-sweden; do ensure_run "$B" "$OUT" $s; done
echo "== soil-water-rest: effective stress against the buoyant weight, water pressure against hydrostatic"
check_case "$V" soil-water-rest 0.02 "$B/validate_liquefaction" submerged "$OUT/soil-water-rest"
echo "== soil-water-rest-3d: the same layer in 3D at 2 cm"
ensure_run "$B" "$OUT" soil-water-rest-3d
check_case "$V" soil-water-rest-3d 0.02 "$B/validate_liquefaction" submerged "$OUT/soil-water-rest-3d"
echo "== soil-water-drag: relative velocity against exp(-lambda t) (eqs. 6.6-6.7)"
check_case "$V" soil-water-drag 0.02 "$B/validate_liquefaction" drag "$OUT/soil-water-drag"
echo "== consolidation-terzaghi: settlement and isochrones against Terzaghi's series (0.05 <= T_v <= 1)"
check_case "$V" consolidation-terzaghi 0.05 "$B/validate_liquefaction" consolidation "$OUT/consolidation-terzaghi"
echo "== consolidation-terzaghi at 2 cm and 0.5 cm (the scene is 1 cm): the error against the spacing, and the finest run stable"
for sp in 0.02 0.005; do
  d="$OUT/consolidation-terzaghi-dx$sp"
  dtv=$(awk -v s="$sp" 'BEGIN{print 0.01 * s}')   # DT 1e-4 s at 1 cm, in proportion
  nst=$(awk -v d="$dtv" 'BEGIN{printf "%d", 2.0 / d + 0.5}')
  if ! run_scene "$B" "$ROOT/data/consolidation-terzaghi/scene.txt" "$d" spacing=$sp dt=$dtv \
      steps=$nst output_every=$((nst / 80)) screen_every=$((nst / 4)) stop_on_warning=1; then
    echo "   the run stopped: $(grep -m1 'stopped\|warning' "$d/dlsph.log")"
    echo "   -> FAIL"; echo "FAIL consolidation-terzaghi-dx$sp" >> "$V"; continue
  fi
  check_case "$V" consolidation-terzaghi-dx$sp 0.05 "$B/validate_liquefaction" consolidation "$d"
done
echo "== consolidation-terzaghi-3d: the same layer in 3D at 2 cm, rollers at every side"
ensure_run "$B" "$OUT" consolidation-terzaghi-3d
check_case "$V" consolidation-terzaghi-3d 0.05 "$B/validate_liquefaction" consolidation "$OUT/consolidation-terzaghi-3d"
echo "== darcy-seepage: the Darcy flux n (v_w - v_s) against k i, the soil's shear against the seepage force (reported)"
check_case "$V" darcy-seepage 0.02 "$B/validate_liquefaction" darcy "$OUT/darcy-seepage"
echo "== liquefied-block-coupled: soil and water fronts (book 6.2.3: the water runs ahead)"
check_case "$V" liquefied-block-coupled - "$B/validate_liquefaction" fronts "$OUT/liquefied-block-coupled"
echo "== embankment-sweden: soil and water fronts (book 6.4: the field runout, about 60 m to the riverbed at x = 91 m)"
check_case "$V" embankment-sweden - "$B/validate_liquefaction" fronts "$OUT/embankment-sweden"
