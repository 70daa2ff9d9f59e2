#!/bin/bash
# The mismatch analysis' proofs on concealed triaxial sets at a larger size than the CI tests
# (test/unit/test_discrepancy_concealed.cpp), and its runs on the real recording sets.
# Usage (from the package root, after a build): bench/results/mismatch/run.sh [BUILD_DIR] [CASES]
#   CASES: any of null rolling adhesion bonds qhe (default: all). Each case writes
#   bench/results/mismatch/<case>/ (the set in set/, its label in set.key.yaml, the report in report/).
set -eo pipefail
export PATH=/usr/bin:/bin:$PATH
B=${1:-build}
CASES=${2:-"null rolling adhesion bonds qhe"}
X=$B/devel/lib/regolith/regolith_explain
R=bench/results/mismatch
# the hidden truth: friction 0.5 spheres in a 60 x 30 mm cell of 4-6 mm grains (about 380 spheres),
# soft grains and a fast quasi-static shear so that one test takes about a second of CPU
CELL="--set sample.height=0.06 --set sample.diameter=0.03 --set sample.d_min=0.004 --set sample.d_max=0.006
      --set youngs_modulus=2e7 --set inertial_number=5e-3 --set max_axial_strain=0.05 --set gravity=9.81 --set porosity=0.42"
gen() {  # case mechanism strength seed noise
  mkdir -p $R/$1
  $X --generate $R/$1/set --key $R/$1/set.key.yaml --mechanism $2 --strength $3 --noise $5 \
     $CELL --set friction=0.5 --set run.seed=$4 --confining 5000,10000,20000,40000 --processes 2
  /usr/bin/time -f "%e s wall, %U s user" -o $R/$1/time.txt \
    $X $R/$1/set --baseline test/data/mismatch/tiny_friction_only.yaml --out $R/$1/report $CELL \
       --free friction=0.2:1.0 --seed 900 --processes 2 2> $R/$1/progress.log
}
for c in $CASES; do
  case $c in
    null) gen null none 0 21 0.03 ;;
    rolling) gen rolling rolling_resistance 0.3 22 0.03 ;;
    adhesion) gen adhesion adhesion 2.0 23 0.03 ;;
    # (bond strengths are searched over 0 .. 4 sigma3_min / pi, 6.4 kPa at 5 kPa: the truth lies inside)
    bonds) gen bonds cementation 4000 24 0.03 ;;
    qhe)  # seed 002's measured peaks against friction-only spheres, half-size sample
      mkdir -p $R/qhe-triaxial
      /usr/bin/time -f "%e s wall, %U s user" -o $R/qhe-triaxial/time.txt \
        $X data/recordings/qhe-triaxial --baseline test/data/mismatch/qhe_friction_only.yaml \
           --out $R/qhe-triaxial --sample-scale 0.5 --set youngs_modulus=5e7 --set inertial_number=5e-3 \
           --set max_axial_strain=0.06 --processes 2 2> $R/qhe-triaxial/progress.log ;;
    *) echo "unknown case $c" >&2; exit 1 ;;
  esac
done
