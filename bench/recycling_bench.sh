#!/bin/bash
# The recycled bed against the plain long bed: the same single-wheel run (regolith_wheel) on a
# plain bin long enough for the whole drive and on a short bin whose window follows the wheel
# (recycling.enabled, terrain/bed_window.hpp), at several packing seeds; steady sinkage, drawbar
# pull and driving torque side by side (doc/terrain.md, "The recycling window").
#
#   bench/recycling_bench.sh OUT [SEEDS]      (default SEEDS "1 2 3"; two runs at a time, 1 thread each)
#
# Environment: BIN (default build/devel/lib/regolith), LANES (default 2), DRIVE (s of drive, default 3.5),
# KINDS (default "plain window": which beds to run), WINDOW_LENGTH, BEHIND and SLAB (m, the window's
# bin length, the bed kept behind the wheel and the slab moved per shift; defaults 0.14, 0.045 and
# 0.014).
set -euo pipefail
out=${1:?usage: recycling_bench.sh OUT [SEEDS]}
seeds=${2:-"1 2 3"}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
B=${BIN:-$root/build/devel/lib/regolith}
lanes=${LANES:-2}
mkdir -p "$out"
# The bed: calibrated FJS-1 grains of 2.5-3.5 mm (config/beds/default.yaml) 50 mm wide, levelled
# at 20 mm. Plain: 0.42 m long (the wheel's whole drive, 0.32 m, with 0.1 m to spare). Window:
# 0.14 m long, 14 mm slabs, 45 mm kept behind the wheel's centre (three wheel radii).
bed_common="--config $root/config/beds/default.yaml --set bin.width=0.05 --set bin.depth=0.02 --set threads=1"
# The wheel: radius 15 mm, width 20 mm, 0.15 + 0.15 kg (2.94 N at 1 g), 8 rad/s at slip 0.3
# (0.084 m/s): 3.5 s of drive, 0.29 m; the steady window is the last 60 %, 0.18 m.
wheel="--radius 0.015 --width 0.02 --wheel-mass 0.15 --mount-mass 0.15 --omega 8 --slip 0.3 \
  --sink-time 0.08 --ramp-time 0.05 --drive-time ${DRIVE:-3.5} --steady-fraction 0.6 --sample-interval 0.005 \
  --vtk-every 0 --threads 1 --quiet"
job() {  # SEED KIND
  local s=$1 kind=$2 dir="$out/${2}_seed$1" extra
  if [ "$kind" = plain ]; then extra="--set bin.length=0.42"; else
    extra="--set bin.length=${WINDOW_LENGTH:-0.14} --set recycling.enabled=true --set recycling.slab=${SLAB:-0.014} --set recycling.behind=${BEHIND:-0.045}"; fi
  mkdir -p "$dir"
  echo "$B/regolith_bed $bed_common $extra --set seed=$s --out $dir/bed" > "$dir/commands.txt"
  echo "$B/regolith_wheel --bed $dir/bed/bed.yaml $wheel --out $dir" >> "$dir/commands.txt"
  { $B/regolith_bed $bed_common $extra --set seed=$s --out "$dir/bed" --quiet > "$dir/bed.log" 2>&1 &&
    $B/regolith_wheel --bed "$dir/bed/bed.yaml" $wheel --out "$dir" > "$dir/wheel.log" 2>&1
  } || echo "FAILED $kind seed $s" >> "$out/failures.txt"
}
echo "# recycling_bench.sh $out \"$seeds\"; $(date -u +%FT%TZ); commit $(git -C "$root" rev-parse --short HEAD)" > "$out/run.txt"
for s in $seeds; do
  for kind in ${KINDS:-plain window}; do
    while [ "$(jobs -rp | wc -l)" -ge "$lanes" ]; do sleep 5; done
    job "$s" "$kind" &
  done
done
wait
echo "# done $(date -u +%FT%TZ)" >> "$out/run.txt"
/usr/bin/python3 "$root/bench/recycling_compare.py" "$out" | tee "$out/summary.md"
