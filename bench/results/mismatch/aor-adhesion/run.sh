#!/bin/bash
# The angle-of-repose adhesion proof: a concealed set (JKR surface energy 0.05 J/m^2 between grains:
# a granular Bond number F_pull-off / weight of about 3 at 1.62 m/s^2 and 0.5 at 9.81 for the 3 mm
# grains; 3 gravities x 2 grain sizes, 500-grain piles, 1 deg noise) made and analysed blind
# against friction-only spheres.
# Usage, from the package root: bench/results/mismatch/aor-adhesion/run.sh [BUILD_DIR]
set -eo pipefail
d=bench/results/mismatch/aor-adhesion
bin=${1:-build}/devel/lib/regolith
rm -rf "$d/set" "$d/set.key.yaml" "$d/report" "$d/report_design_seeds3"
/usr/bin/time -v "$bin/regolith_explain" --generate "$d/set" --key "$d/set.key.yaml" --test angle_of_repose \
  --mechanism adhesion --strength 0.05 --gravities 9.81,3.71,1.62 --grain-sizes 0.003,0.0045 \
  --angle-noise 1.0 --noise-seed 91 --config "$d/aor_500.yaml" --processes 2 2> "$d/generate.log"
/usr/bin/time -v "$bin/regolith_explain" "$d/set" --baseline test/data/mismatch/aor_friction_only.yaml \
  --out "$d/report" --config "$d/aor_500.yaml" --candidates adhesion,rolling_resistance,stiffness,damping \
  --noise-seeds 1 --seed 300 --processes 2 2> "$d/analysis.log"
# the same set with three design seeds per point (each design point the mean of three piles)
/usr/bin/time -v "$bin/regolith_explain" "$d/set" --baseline test/data/mismatch/aor_friction_only.yaml \
  --out "$d/report_design_seeds3" --config "$d/aor_500.yaml" --candidates adhesion,rolling_resistance,stiffness,damping \
  --noise-seeds 1 --seed 300 --design-seeds 3 --processes 2 2> "$d/analysis_design_seeds3.log"
