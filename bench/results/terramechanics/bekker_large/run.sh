#!/bin/bash
# Plate sinkage at the scale Bekker's fit needs: config/beds/fjs1_bekker.yaml (calibrated FJS-1,
# 200 x 200 x 80 mm, about 110,000 grains of 2.5-3.5 mm) prepared at 1 g, saved, then two circular
# plates of 40 and 55 mm (13 and 18 grains across) pushed 18 mm (6 d50) at 0.02 m/s, the bed reset
# between them.
#   bench/results/terramechanics/bekker_large/run.sh [BUILD_DIR] [OUT]   (defaults build, this folder)
# Writes OUT/plate_1g (curves, fit, plots, command.txt) and OUT/bed (the saved bed: its checkpoint
# is not kept in the repository); the log on stdout.
set -eo pipefail
export PATH=/usr/bin:/bin:$PATH
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../../.." && pwd)
B=${1:-$root/build}/devel/lib/regolith
OUT=${2:-$here}
cd "$root"
export OMP_WAIT_POLICY=passive
if [ ! -f "$OUT/bed/bed.yaml" ]; then
  /usr/bin/time -f "bed preparation: %e s wall, %U s user CPU" \
    "$B/regolith_bed" --config config/beds/fjs1_bekker.yaml --out "$OUT/bed" --quiet
fi
/usr/bin/time -f "plate pushes: %e s wall, %U s user CPU" \
  "$B/regolith_terramechanics" plate --bed "$OUT/bed/bed.yaml" --out "$OUT/plate_1g" \
  --set "plate.widths=[0.040, 0.055]" --set push.speed=0.02 --set push.max_sinkage=0.018 \
  --set run.progress_interval=0.05
