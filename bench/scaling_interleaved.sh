#!/bin/bash
# Cost per particle-step against N with the sizes interleaved round by round (N1 N2 N3, N1 N2 N3,
# ...), so that this VM's slow drift in speed does not pose as a dependence on N:
#   bench/scaling_interleaved.sh [ROUNDS=3] [N list="5000 20000 80000"] [threads="1 2"]
# Needs a build (REGOLITH_BENCH or $BUILD_DIR as in common.sh); columns are cached in $BENCH_WORK.
# Prints every run and, per (N, T), the median and its ratio to the smallest N's median.
set -eo pipefail
R=${1:-3} NS=${2:-"5000 20000 80000"} TS=${3:-"1 2"}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
ensure_bench_binary
res=$BENCH_WORK/scaling_interleaved_$(date +%Y%m%d_%H%M%S).txt
echo "# scaling_interleaved.sh $R \"$NS\" \"$TS\" $(date -Is), $(nproc) cores; $BENCH_BIN" | tee "$res"
for N in $NS; do "$BENCH_BIN" --n "$N" --prepare --work "$BENCH_WORK" >/dev/null; done
for ((r = 0; r < R; r++)); do
  for T in $TS; do
    for N in $NS; do
      ns=$("$BENCH_BIN" --n "$N" --threads "$T" --work "$BENCH_WORK" 2>&1 | awk '/^ns_per_particle_step/ {print $2}')
      echo "run round $r T $T N $N ns_per_particle_step $ns" | tee -a "$res"
    done
  done
done
python3 - "$res" <<'PY'
import sys, statistics as st, collections
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    f = line.split()
    if f and f[0] == "run": runs[(int(f[4]), int(f[6]))].append(float(f[8]))
for T in sorted({t for t, _ in runs}):
    ns = sorted(n for t, n in runs if t == T)
    base = st.median(runs[(T, ns[0])])
    for n in ns:
        m = st.median(runs[(T, n)])
        print(f"T {T} N {n:6d} median {m:7.2f} ns  runs {' '.join(f'{v:.1f}' for v in runs[(T, n)])}  / N={ns[0]}: {m / base:.2f}")
PY
echo "# raw runs: $res"
