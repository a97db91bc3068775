#!/bin/sh
# Book Figs. 6.11 and 6.13: horizontal displacements at the three measuring points of
# Hamada's tilted box (6.3), with the test's stable values of Table 6.4.
set -eu
B=$1; OUT=$2; FIG=$3
D=$(dirname "$0")
. "$D/../common.sh"; . "$D/soil_common.sh"; . "$D/liquefaction_common.sh"
ensure_run "$B" "$OUT" shaking-table-hamada
hamada_points "$FIG/fig-6.11.png" 6 "u_x [cm]" \
  "Fig. 6.11/6.13: horizontal displacement at the measuring points, Hamada's box (6.3; the tilt is at t = 0 of the run)" \
  9.6 2.5 1.0 "test (Table 6.4)"
