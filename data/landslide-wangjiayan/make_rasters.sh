#!/bin/sh
# Writes the approximated terrain of the Wangjiayan landslide (README.md) as two ESRI ASCII
# grids beside this script: ground.asc, the pre-failure ground, and thickness.asc, the release
# thickness. 15 m cells over 1,200 m x 900 m; x down the slope, y across it.
#   ground: a slope falling 350 m over 550 m (32.5 deg) onto the level valley floor of the town.
#   release: a paraboloid lens under the slope, centred at x = 260 m, y = 450 m, half-axes
#   250 m (x) and 200 m (y), 61 m thick at the centre: 4.8e6 m3 (book 7.4). The lens lies
#   inside the grid (from x = 10 m), so that its whole volume is in the rasters and a section
#   along y = 450 m (section.txt) meets the terrain at both ends of the release.
set -eu
cd "$(dirname "$0")"
awk 'BEGIN {
  nx = 80; ny = 60; c = 15; pi = atan2(0, -1)
  for (f = 0; f < 2; f++) {
    out = f == 0 ? "ground.asc" : "thickness.asc"
    printf "ncols %d\nnrows %d\nxllcorner 0\nyllcorner 0\ncellsize %d\nNODATA_value -9999\n", nx, ny, c > out
    for (r = 0; r < ny; r++) {
      y = (ny - 1 - r + 0.5) * c; line = ""
      for (k = 0; k < nx; k++) {
        x = (k + 0.5) * c
        z = x < 550 ? 350 * (550 - x) / 550 : 0
        if (f == 1) { q = ((x - 260) / 250) ^ 2 + ((y - 450) / 200) ^ 2; z = q < 1 ? 61.1 * (1 - q) : 0 }
        line = line (k ? " " : "") sprintf("%.3f", z)
      }
      print line > out
    }
    close(out)
  } }'
