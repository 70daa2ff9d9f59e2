#!/bin/bash
# The full-size angle-of-repose proof: a concealed set (rolling friction 0.3, 3 gravities x 2 grain
# sizes, 2000-grain piles, 1 deg noise) made and analysed blind against friction-only spheres.
# Usage, from the package root: bench/results/mismatch/aor-rolling/run.sh [BUILD_DIR]
set -eo pipefail
d=bench/results/mismatch/aor-rolling
bin=${1:-build}/devel/lib/regolith
rm -rf "$d/set" "$d/set.key.yaml" "$d/report"
/usr/bin/time -v nice -n 5 "$bin/regolith_explain" --generate "$d/set" --key "$d/set.key.yaml" --test angle_of_repose \
  --mechanism rolling_resistance --strength 0.3 --gravities 9.81,3.71,1.62 --grain-sizes 0.003,0.0045 \
  --angle-noise 1.0 --noise-seed 77 --config "$d/aor_2000.yaml" --processes 1 2> "$d/generate.log"
/usr/bin/time -v nice -n 5 "$bin/regolith_explain" "$d/set" --baseline test/data/mismatch/aor_friction_only.yaml \
  --out "$d/report" --config "$d/aor_2000.yaml" --candidates rolling_resistance,size_distribution,stiffness,damping \
  --noise-seeds 1 --seed 300 --processes 1 --in-process 2> "$d/analysis.log"
