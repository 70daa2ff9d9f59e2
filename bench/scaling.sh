#!/bin/bash
# Cost per particle-step of regolith against N and threads:
#   bench/scaling.sh [REPEATS] [N list] [thread list]   (defaults: 3, "5000 20000 80000", "1 2")
# Best-of and median of REPEATS runs of the reference problem, the sizes in turn within each
# repeat (this VM's speed drifts over minutes: the drift then hits every size alike), and each
# median's cost relative to the smallest N's (columns settled once and cached; the N = 80000
# column takes a while to settle the first time).
# One-thread runs go on CPU $BENCH_CPU when it is set; BENCH_CPUS="0 1" runs each one-thread case
# once on each listed CPU per repeat instead, and summarises them per CPU (the vCPUs of this VM
# differ in speed: bench/README.md, "pinned runs").
set -eo pipefail
R=${1:-3} NS=${2:-"5000 20000 80000"} TS=${3:-"1 2"}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/common.sh"
ensure_bench_binary
res=$BENCH_WORK/scaling_$(date +%Y%m%d_%H%M%S).txt
CPUS=${BENCH_CPUS:-${BENCH_CPU:--}}
for c in $CPUS; do [ "$c" = - ] || require_cpu BENCH_CPUS "$c"; done
echo "# scaling.sh $R \"$NS\" \"$TS\" on $(hostname) $(date -Is), $(nproc) cores; one-thread runs on CPU(s) $CPUS" | tee "$res"
for N in $NS; do "$BENCH_BIN" --n "$N" --prepare --work "$BENCH_WORK" >"$BENCH_WORK/prep_regolith_N$N.log" 2>&1; done
for ((k = 0; k < R; k++)); do  # repeats outermost: noise spreads over all cases alike
  for N in $NS; do
    for T in $TS; do
      cpus=-
      [ "$T" = 1 ] && cpus=$CPUS
      for c in $cpus; do
        log=$BENCH_WORK/scal_N${N}_T$T.log
        if [ "$c" = - ]; then "$BENCH_BIN" --n "$N" --threads "$T" --work "$BENCH_WORK" >"$log" 2>&1
        else taskset -c "$c" "$BENCH_BIN" --n "$N" --threads "$T" --work "$BENCH_WORK" >"$log" 2>&1; fi
        mem=$(awk '/^peak_memory_bytes_per_particle/ {print $2}' "$log")
        cpp=$(awk '/^contacts_per_particle/ {print $2}' "$log")
        echo "run N $N T $T rep $k pps $(pps_of "$log") mem_B_per_particle $mem contacts_per_particle $cpp cpu $c" | tee -a "$res"
      done
    done
  done
done
python3 - "$res" <<'PY'
import sys, statistics as st, collections
runs = collections.defaultdict(list); mem = {}
for line in open(sys.argv[1]):
    f = line.split()
    if f and f[0] == "run":
        cpu = f[14] if len(f) > 14 else "-"
        key = (int(f[2]), int(f[4]), cpu)
        runs[key].append(float(f[8])); mem[key] = f[10]
# the issue's measure: median cost per particle-step relative to the smallest N at the same T (and CPU)
smallest = {(T, c): st.median(runs[(min(n for n, t, cc in runs if t == T and cc == c), T, c)]) for _, T, c in runs}
print(f"{'N':>6} {'T':>2} {'CPU':>3} | {'ns/particle-step best':>21} {'median':>7} | {'/ smallest N':>12} | {'M p-steps/s best':>16} | {'peak B/particle':>15}")
for (N, T, c), v in sorted(runs.items()):
    print(f"{N:>6} {T:>2} {c:>3} | {1e9/max(v):21.1f} {1e9/st.median(v):7.1f} | {smallest[(T, c)]/st.median(v):12.2f} | {max(v)/1e6:16.2f} | {mem[(N, T, c)]:>15}")
PY
echo "# raw runs: $res"
