#!/bin/sh
# Book Fig. 6.7: the coupled model of the liquefied block (6.2.3, Table 6.2), water (blue) and
# soil (brown) on the same lattice, at t = 1 to 6 s.
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"; . "$D/soil_common.sh"; . "$D/liquefaction_common.sh"
ensure_run "$B" "$OUT" liquefied-block-coupled
phase_frames "$OUT/liquefied-block-coupled/MOVE.MGF" "$OUT/liquefied-block-coupled" 1 2 3 4 5 6
configurations "$FIG/fig-6.7.png" "Fig. 6.7: liquefied block, soil-water coupled, 6.2.3 (geosph NNB=3; water blue, soil brown)" \
  "$OUT/liquefied-block-coupled" "-0.02:1.0" "-0.02:0.25" "3,2" 1 2 3 4 5 6
