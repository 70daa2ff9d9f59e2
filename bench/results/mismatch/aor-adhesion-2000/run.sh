#!/bin/bash
# The angle-of-repose adhesion proof at the full-size proof's piles: a concealed set (JKR surface
# energy 0.03 J/m^2 between grains whose rolling friction is 0.3, friction 0.5; 3 gravities x 2
# grain sizes; 2000-grain piles of bench/results/mismatch/aor-rolling/aor_2000.yaml; 1 deg noise)
# made and analysed blind against the same spheres without adhesion (test/data/mismatch/aor_rolling_spheres.yaml).
# Usage, from the package root: bench/results/mismatch/aor-adhesion-2000/run.sh [BUILD_DIR] [PROCESSES]
set -eo pipefail
d=bench/results/mismatch/aor-adhesion-2000
cfg=bench/results/mismatch/aor-rolling/aor_2000.yaml
bin=${1:-build}/devel/lib/regolith
np=${2:-2}
rm -rf "$d/set" "$d/set.key.yaml" "$d/report"
/usr/bin/time -v "$bin/regolith_explain" --generate "$d/set" --key "$d/set.key.yaml" --test angle_of_repose \
  --mechanism adhesion --strength 0.03 --gravities 9.81,3.71,1.62 --grain-sizes 0.003,0.0045 \
  --angle-noise 1.0 --noise-seed 93 --config "$cfg" --set run.seed=23 --set particle_particle.rolling_friction=0.3 \
  --processes "$np" 2> "$d/generate.log"
/usr/bin/time -v "$bin/regolith_explain" "$d/set" --baseline test/data/mismatch/aor_rolling_spheres.yaml \
  --out "$d/report" --config "$cfg" --candidates adhesion,size_distribution,boundary_friction,stiffness,damping \
  --noise-seeds 1 --seed 310 --processes "$np" 2> "$d/analysis.log"
