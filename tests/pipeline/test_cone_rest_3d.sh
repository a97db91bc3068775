#!/bin/sh
# A cohesionless cone below its friction angle stands in 3D (data/cone-rest-3d: slopes of
# 20 deg, phi 30 deg, c 0, 2 cm, six particles high; docs/validation-3d.md):
#  - with the 3D default, the free-surface particles at the pressure of their depth
#    (free_surface_depth 0.5, docs/physics-bingham.md), its centre of mass falls by less than
#    10 % in 0.6 s (measured 5.4 %) and its mean radius grows by less than 3 % (1.6 %);
#  - with the book's p = 0 on the surface (free_surface_depth 0), the case these bounds refuse,
#    its strengthless skin slides: the centre of mass falls by more than 20 % (34 %).
# usage: test_cone_rest_3d.sh BUILD SRC
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-cone-rest.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# measures DIR: the centre of mass height and the mean radius, first frame and last
measures() {
  awk '/^# frame/ { if (n) { z = sz / n; r = sr / n; if (!f) { z0 = z; r0 = r; f = 1 } } n = sz = sr = 0; next }
       /^#/ || NF == 0 { next }
       $2 == 1 { n++; sz += $5; sr += sqrt($3 * $3 + $4 * $4) }
       END { z = sz / n; r = sr / n; printf "%.5f %.5f %.4f %.4f\n", z0, z, (z0 - z) / z0, (r - r0) / r0 }' "$1/MOVE.MGF"
}
run_scene "$B" "$S/data/cone-rest-3d/scene.txt" "$W/depth" steps=120 output_every=60
run_scene "$B" "$S/data/cone-rest-3d/scene.txt" "$W/book" steps=120 output_every=60 free_surface_depth=0
grep -q '^0.5 *FSDEPTH' "$W/depth/2.dat" || fail "3D Bingham does not default to FSDEPTH 0.5"
set -- $(measures "$W/depth"); drop=$3; spread=$4
echo "free_surface_depth 0.5: centre of mass $1 -> $2 m (falls $drop), mean radius grows $spread"
awk -v d="$drop" -v s="$spread" 'BEGIN{exit !(d < 0.10 && s < 0.03)}' || fail "the cone below phi does not stand"
set -- $(measures "$W/book"); drop0=$3
echo "free_surface_depth 0 (p = 0): centre of mass $1 -> $2 m (falls $drop0), mean radius grows $4"
awk -v d="$drop0" 'BEGIN{exit !(d > 0.20)}' || fail "the control with p = 0 no longer slides (is the test still telling?)"
echo "test_cone_rest_3d: ok"
