#!/bin/sh
# Book Fig. 6.8: velocity vectors of the soil in the coupled model of the liquefied block
# (6.2.3) at t = 1 to 6 s.
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"; . "$D/soil_common.sh"; . "$D/liquefaction_common.sh"
ensure_run "$B" "$OUT" liquefied-block-coupled
phase_frames "$OUT/liquefied-block-coupled/MOVE.MGF" "$OUT/liquefied-block-coupled" 1 2 3 4 5 6
vectors "$FIG/fig-6.8.png" "Fig. 6.8: velocities of the soil, 6.2.3 coupled (arrows: 0.05 s of travel)" \
  "$OUT/liquefied-block-coupled" "-0.02:1.0" "-0.02:0.25" "3,2" 2 0.05 1 2 3 4 5 6
