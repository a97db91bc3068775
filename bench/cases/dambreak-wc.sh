#!/bin/sh
# The dam break of dambreak.sh with the weakly compressible scheme (eq. 6.2) on the same
# particles and steps (each sub-stepped to the sound-speed bound).
SCHEME=weakly-compressible exec "$(dirname "$0")/dambreak.sh" "$@"
