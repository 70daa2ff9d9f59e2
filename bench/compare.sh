#!/bin/bash
# regolith against LIGGGHTS 3.8 on the reference problem, side by side:
#   bench/compare.sh [REPEATS] [N list] [thread/process list] [ORDER]
#   (defaults: 5, "5000 20000", "1 2", pairs)
# For each N and each count P, REPEATS pairs of runs (regolith on P threads, LIGGGHTS on P MPI
# processes), the two engines alternating which goes first, so that the noise of a shared machine
# hits both alike. ORDER=pairs runs the repeats of one (N, P) back to back; ORDER=rounds runs
# every (N, P) once per round, so that the machine's drift over minutes also hits every size
# alike (use it to compare the cost across N). Prints every run, then per (N, P) best-of and
# median of each engine, the ratios of best-of and of medians, the median of the per-pair ratios
# (ratio > 1: regolith faster), and each engine's median cost per particle-step relative to the
# smallest N at the same P.
set -eo pipefail
R=${1:-5} NS=${2:-"5000 20000"} PS=${3:-"1 2"} ORDER=${4:-pairs}
[ "$ORDER" = pairs ] || [ "$ORDER" = rounds ] || { echo "ORDER must be pairs or rounds, not '$ORDER'" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
ensure_bench_binary
export REGOLITH_BENCH=$BENCH_BIN
command -v mpirun >/dev/null && command -v liggghts >/dev/null ||
  { echo "needs liggghts and mpirun (apt-get install -y liggghts)" >&2; exit 2; }
res=$BENCH_WORK/compare_$(date +%Y%m%d_%H%M%S).txt
echo "# compare.sh $R \"$NS\" \"$PS\" $ORDER on $(hostname) $(date -Is), $(nproc) cores; regolith $BENCH_BIN; one-process runs on CPU ${BENCH_CPU:-any}" | tee "$res"
for N in $NS; do  # caches first (both engines), untimed
  "$BENCH_BIN" --n "$N" --prepare --work "$BENCH_WORK" >"$BENCH_WORK/prep_regolith_N$N.log" 2>&1
  [ -f "$BENCH_WORK/col_N$N.restart" ] || "$LIGGGHTS_RUN" "$N" 1 >/dev/null
done
one() {  # engine N P -> prints pps
  local log=$BENCH_WORK/cmp_$1_N$2_P$3.log
  if [ "$1" = regolith ]; then on_cpu "$3" "$BENCH_BIN" --n "$2" --threads "$3" --work "$BENCH_WORK" >"$log" 2>&1
  else on_cpu "$3" "$LIGGGHTS_RUN" "$2" "$3" >"$log" 2>&1; fi
  pps_of "$log"
}
pair() {  # N P k: one pair of runs, the engines alternating which goes first
  local a b
  if (($3 % 2 == 0)); then a=$(one regolith $1 $2); b=$(one liggghts $1 $2)
  else b=$(one liggghts $1 $2); a=$(one regolith $1 $2); fi
  echo "run N $1 P $2 rep $3 regolith $a liggghts $b" | tee -a "$res"
}
if [ "$ORDER" = rounds ]; then
  for ((k = 0; k < R; k++)); do for N in $NS; do for P in $PS; do pair $N $P $k; done; done; done
else
  for N in $NS; do for P in $PS; do for ((k = 0; k < R; k++)); do pair $N $P $k; done; done; done
fi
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
# cost per particle-step (1 / median pps) relative to the smallest N at the same P, per engine
print(f"{'N':>6} {'P':>2} | {'regolith ns':>11} {'/ smallest N':>12} | {'LIGGGHTS ns':>11} {'/ smallest N':>12}")
for (N, P), v in sorted(runs.items()):
    n0 = min(n for n, p in runs if p == P)
    base = runs[(n0, P)]
    ca, cb = 1e9 / st.median([x[0] for x in v]), 1e9 / st.median([x[1] for x in v])
    a0, b0 = 1e9 / st.median([x[0] for x in base]), 1e9 / st.median([x[1] for x in base])
    print(f"{N:>6} {P:>2} | {ca:11.1f} {ca/a0:12.2f} | {cb:11.1f} {cb/b0:12.2f}")
PY
echo "# raw runs: $res"
