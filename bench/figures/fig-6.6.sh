#!/bin/sh
# Book Fig. 6.6: velocity distributions within the liquefied sand (6.2.2) at t = 1 to 6 s.
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"; . "$D/soil_common.sh"; . "$D/liquefaction_common.sh"
ensure_run "$B" "$OUT" liquefied-block
phase_frames "$OUT/liquefied-block/MOVE.MGF" "$OUT/liquefied-block" 1 2 3 4 5 6
vectors "$FIG/fig-6.6.png" "Fig. 6.6: velocities of the liquefied sand, 6.2.2 (arrows: 0.05 s of travel)" \
  "$OUT/liquefied-block" "-0.02:1.0" "-0.02:0.25" "3,2" 1 0.05 1 2 3 4 5 6
