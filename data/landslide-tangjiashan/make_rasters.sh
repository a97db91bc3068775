#!/bin/sh
# Writes the approximated terrain of the Tangjiashan landslide (README.md) as two ESRI ASCII
# grids beside this script: ground.asc, the pre-failure ground, and thickness.asc, the release
# thickness. 20 m cells over 1,500 m x 1,500 m; x across the valley, y along it (the river
# flows to +y).
#   ground: the west slope falls 650 m over 900 m (35.8 deg) to the river bed at x = 900-1000 m,
#   the east slope rises at 30 deg from x = 1000 m; the whole valley falls 2 % along y.
#   release: a paraboloid lens under the west slope, centred at x = 450 m, y = 750 m, half-axes
#   350 m (x) and 300 m (y), 125 m thick at the centre: 2.06e7 m3 (the book's 2,569 particles
#   at 20 m).
set -eu
cd "$(dirname "$0")"
awk -v what="${1:-both}" 'BEGIN {
  n = 75; c = 20; pi = atan2(0, -1)
  for (f = 0; f < 2; f++) {
    out = f == 0 ? "ground.asc" : "thickness.asc"
    printf "ncols %d\nnrows %d\nxllcorner 0\nyllcorner 0\ncellsize %d\nNODATA_value -9999\n", n, n, c > out
    for (r = 0; r < n; r++) {
      y = (n - 1 - r + 0.5) * c; line = ""
      for (k = 0; k < n; k++) {
        x = (k + 0.5) * c
        if (x < 900) z = 650 * (900 - x) / 900
        else if (x < 1000) z = 0
        else z = (x - 1000) * sin(pi / 6) / cos(pi / 6)
        z += 0.02 * (1500 - y)
        if (f == 1) { q = ((x - 450) / 350) ^ 2 + ((y - 750) / 300) ^ 2; z = q < 1 ? 125 * (1 - q) : 0 }
        line = line (k ? " " : "") sprintf("%.3f", z)
      }
      print line > out
    }
    close(out)
  } }'
