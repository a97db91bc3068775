#!/bin/sh
# Book Fig. 6.5: the liquefied sand block of the model test (6.2.2, single phase, Table 6.1)
# at t = 1 to 6 s.
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"; . "$D/soil_common.sh"; . "$D/liquefaction_common.sh"
ensure_run "$B" "$OUT" liquefied-block
phase_frames "$OUT/liquefied-block/MOVE.MGF" "$OUT/liquefied-block" 1 2 3 4 5 6
configurations "$FIG/fig-6.5.png" "Fig. 6.5: liquefied sand block, 6.2.2 (geosph NNB=2, eta 1 Pa s, 1 cm)" \
  "$OUT/liquefied-block" "-0.02:1.0" "-0.02:0.25" "3,2" 1 2 3 4 5 6
