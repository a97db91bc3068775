#!/bin/sh
# The stored references are tight enough to notice a change of one constant of one term: for
# each mode one constant is moved by 1 % on top of its recipe, and the diff against the stored
# outputs must fail on values (not on a failed run), while the unperturbed recipe passes.
set -eu
B=$1; S=$2
fail() { echo "FAIL: $*"; exit 1; }
perturbed() {  # NAME KEY=VALUE: the diff of the perturbed run must find values outside
  out=$("$S/tests/pipeline/reference.sh" check "$B" "$S" "$1" "$2" 2>&1) &&
    fail "$1 with $2 still matches its reference: the tolerances are too loose"
  echo "$out" | grep -Eq ' [1-9][0-9]* outside the tolerance' ||
    fail "$1 with $2: the run failed instead of the diff: $(echo "$out" | tail -2)"
  echo "$1 with $2: $(echo "$out" | grep -m1 'outside the tolerance')"
}
"$S/tests/pipeline/reference.sh" check "$B" "$S" shear-mcc >/dev/null || fail "shear-mcc does not match unperturbed"
perturbed dambreak viscosity=1.717e-3             # water: the viscous term (Table 4.1: 1.7e-3)
perturbed dambreak-wc density_diffusion=0.101      # weakly compressible: delta-SPH (0.1)
perturbed slump-4 cohesion=505                    # Bingham: the yield stress of eq. 4.8 (500 Pa)
perturbed sliding-block wall_friction=20.2        # Coulomb walls: delta (20 deg)
perturbed shear-elastic young=1.01e5              # elastic: E of eq. 2.57 (100 kPa)
perturbed column-collapse friction_angle=20.0     # Drucker-Prager: phi (19.8 deg)
perturbed shear-mcc M=1.5655                      # Cam-Clay: the critical state ratio (1.55)
perturbed shear-mcc-ocr2 ocr=2.02                 # Cam-Clay: p_c0 through the OCR (2)
echo "reference sensitivity: ok"
