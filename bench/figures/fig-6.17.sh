#!/bin/sh
# Book Fig. 6.17: the liquefied road embankment in northern Sweden (6.4, Table 6.6) at 20 s
# intervals, water blue, soil brown; the riverbed is 60 m from the right toe (x = 91 m).
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"; . "$D/soil_common.sh"; . "$D/liquefaction_common.sh"
ensure_run "$B" "$OUT" embankment-sweden
phase_frames "$OUT/embankment-sweden/MOVE.MGF" "$OUT/embankment-sweden" 0 20 40 60 80 100
configurations "$FIG/fig-6.17.png" "Fig. 6.17: liquefied embankment, Sweden 1983 (geosph NNB=3, 0.5 m; section approximated)" \
  "$OUT/embankment-sweden" "-62:93" "-2:8" "6,1" 0 20 40 60 80 100
