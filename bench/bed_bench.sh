#!/bin/bash
# Soil-bed benchmark (terrain/bed.hpp, regolith_bed): preparation time, step speed and memory per
# grain of beds of N grains on T threads, beside the engine's reference benchmark (regolith_bench,
# bench/README.md) at the same particle count, run in turn in one invocation.
#   bench/bed_bench.sh [Ns] [T]          (default "50000 200000" 2)
# A bed of N grains is config/beds/default.yaml (calibrated FJS-1, 2.5-3.5 mm grains) in a bin
# 30 mm deep whose length and width (2.5 : 1) hold about N grains at the default preparation's
# packing. The bed is prepared once (its preparation time is one of the results), then stepped
# BED_STEPS steps (default 2000) after its preparation; the reference settles its column once
# (cached in $BENCH_WORK), warms up 500 steps and times BED_STEPS steps.
# Environment: BUILD_DIR (default build), BENCH_WORK (default /tmp/regolith-bench), BED_STEPS,
# BED_CONFIG (default config/beds/default.yaml).
# Writes its lines to stdout; run it with nice in the background and keep the output:
#   nice -n 10 bench/bed_bench.sh > bench/results/bed_$(date -u +%Y%m%d).txt 2>&1 &
set -eo pipefail
export PATH=/usr/bin:/bin:$PATH
cd "$(dirname "$0")/.."
NS=${1:-"50000 200000"}
T=${2:-2}
BUILD_DIR=${BUILD_DIR:-build}
BENCH_WORK=${BENCH_WORK:-/tmp/regolith-bench}
STEPS=${BED_STEPS:-2000}
CONFIG=${BED_CONFIG:-config/beds/default.yaml}
BIN=$BUILD_DIR/devel/lib/regolith
for b in regolith_bed regolith_bench; do
  [ -x "$BIN/$b" ] || { echo "bed_bench: $BIN/$b missing: build it first (cmake --build $BUILD_DIR --target $b)" >&2; exit 1; }
done
mkdir -p "$BENCH_WORK"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
echo "# bed_bench.sh $NS on $T threads; $(date -u +%Y-%m-%dT%H:%M:%SZ); commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "# host: $(nproc) CPUs; load average $(cut -d' ' -f1-3 /proc/loadavg)"
for N in $NS; do
  # bulk volume per grain: mean grain volume 1.453e-8 m^3 (uniform 2.5-3.5 mm) / solid fraction 0.53
  read -r L W <<<"$(python3 -c "import math; v=$N*1.453e-8/0.53/0.03; w=math.sqrt(v/2.5); print(f'{2.5*w:.4f} {w:.4f}')")"
  OUT=$BENCH_WORK/bed_N$N
  echo "## bed N~$N: bin $L x $W x 0.03 m"
  echo "command: $BIN/regolith_bed --config $CONFIG --set bin.length=$L --set bin.width=$W --set bin.depth=0.03 --set threads=$T --out $OUT --steps $STEPS --quiet"
  "$BIN/regolith_bed" --config "$CONFIG" --set bin.length=$L --set bin.width=$W --set bin.depth=0.03 \
    --set threads=$T --out "$OUT" --steps "$STEPS" --quiet
  NB=$(awk '/^stats:/{s=1} s&&/^  particles:/{print $2; exit}' "$OUT/bed.yaml")
  echo "## reference problem at N=$NB (regolith_bench, column collapse, 1.5 mm spheres)"
  "$BIN/regolith_bench" --n "$NB" --prepare --prep-threads "$T" --work "$BENCH_WORK" >"$BENCH_WORK/prep_ref_N$NB.log" 2>&1 ||
    { tail -5 "$BENCH_WORK/prep_ref_N$NB.log"; exit 1; }
  echo "command: $BIN/regolith_bench --n $NB --threads $T --work $BENCH_WORK --warm 500 --steps $STEPS"
  "$BIN/regolith_bench" --n "$NB" --threads "$T" --work "$BENCH_WORK" --warm 500 --steps "$STEPS" | tail -6
done
echo "# done $(date -u +%Y-%m-%dT%H:%M:%SZ); load average $(cut -d' ' -f1-3 /proc/loadavg)"
