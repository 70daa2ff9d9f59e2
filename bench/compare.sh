#!/bin/bash
# regolith against LIGGGHTS 3.8 on the reference problem, side by side:
#   bench/compare.sh [REPEATS] [N list] [thread/process list]     (defaults: 5, "5000 20000", "1 2")
# For each N and each count P, REPEATS pairs of runs (regolith on P threads, LIGGGHTS on P MPI
# processes), the two engines alternating which goes first, so that the noise of a shared machine
# hits both alike. Prints every run, then per (N, P) best-of and median of each engine, the ratios
# of best-of and of medians, and the median of the per-pair ratios. Ratio > 1: regolith faster.
set -eo pipefail
R=${1:-5} NS=${2:-"5000 20000"} PS=${3:-"1 2"}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
ensure_bench_binary
export REGOLITH_BENCH=$BENCH_BIN
command -v mpirun >/dev/null && command -v liggghts >/dev/null ||
  { echo "needs liggghts and mpirun (apt-get install -y liggghts)" >&2; exit 2; }
res=$BENCH_WORK/compare_$(date +%Y%m%d_%H%M%S).txt
echo "# compare.sh $R \"$NS\" \"$PS\" on $(hostname) $(date -Is), $(nproc) cores; regolith $BENCH_BIN" | tee "$res"
for N in $NS; do  # caches first (both engines), untimed
  "$BENCH_BIN" --n "$N" --prepare --work "$BENCH_WORK" >"$BENCH_WORK/prep_regolith_N$N.log" 2>&1
  [ -f "$BENCH_WORK/col_N$N.restart" ] || "$LIGGGHTS_RUN" "$N" 1 >/dev/null
done
one() {  # engine N P -> prints pps
  local log=$BENCH_WORK/cmp_$1_N$2_P$3.log
  if [ "$1" = regolith ]; then "$BENCH_BIN" --n "$2" --threads "$3" --work "$BENCH_WORK" >"$log" 2>&1
  else "$LIGGGHTS_RUN" "$2" "$3" >"$log" 2>&1; fi
  pps_of "$log"
}
for N in $NS; do
  for P in $PS; do
    for ((k = 0; k < R; k++)); do
      if ((k % 2 == 0)); then a=$(one regolith $N $P); b=$(one liggghts $N $P)
      else b=$(one liggghts $N $P); a=$(one regolith $N $P); fi
      echo "run N $N P $P rep $k regolith $a liggghts $b" | tee -a "$res"
    done
  done
done
python3 - "$res" <<'PY'
import sys, statistics as st, collections
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    f = line.split()
    if f and f[0] == "run":
        runs[(int(f[2]), int(f[4]))].append((float(f[8]), float(f[10])))
print(f"{'N':>6} {'P':>2} | {'regolith best':>13} {'median':>8} | {'LIGGGHTS best':>13} {'median':>8} | "
      f"{'ratio best':>10} {'ratio med':>9} {'med pair':>8}   (M particle-steps/s)")
for (N, P), v in sorted(runs.items()):
    a = [x[0] for x in v]; b = [x[1] for x in v]
    pr = st.median([x / y for x, y in v])
    print(f"{N:>6} {P:>2} | {max(a)/1e6:13.2f} {st.median(a)/1e6:8.2f} | {max(b)/1e6:13.2f} {st.median(b)/1e6:8.2f} | "
          f"{max(a)/max(b):10.2f} {st.median(a)/st.median(b):9.2f} {pr:8.2f}")
PY
echo "# raw runs: $res"
