#!/bin/bash
# Spheres against clumps on the reference problem, same sphere count, interleaved:
#   bench/clump_bench.sh [ROUNDS=3] [N=20000] [THREADS="2 1"] [TEMPLATE=config/clumps/fjs1_general.yaml]
# The clump column is regolith_bench --clumps TEMPLATE (N / members clumps of the template, scaled
# so that a member has the spheres' radius; see src/tools/regolith_bench.cpp). Both columns are
# settled once and cached under $BENCH_WORK (the clump one takes minutes). Each round runs, per
# thread count, the spheres and the clumps back to back, alternating which goes first; prints
# every run (ns per sphere-step of wall and of CPU time, end kinetic energy, fused steps,
# reorders) and, per thread count, the medians, their ratio and the median of the per-pair
# ratios (clumps / spheres), of wall and of CPU time.
# Environment: REGOLITH_BENCH (binary), BENCH_WORK, BENCH_CPU=C (pin one-thread runs to CPU C),
# CLUMP_FUSED=0 (the clump runs with the plain loops: --fused 0).
set -eo pipefail
R=${1:-3} N=${2:-20000} TS=${3:-"2 1"}
source "$(dirname "$0")/common.sh"
TEMPLATE=${4:-$bench_root/config/clumps/fjs1_general.yaml}
[ -f "$TEMPLATE" ] || { echo "template $TEMPLATE not found" >&2; exit 2; }
ensure_bench_binary
echo "clump_bench: binary $BENCH_BIN N $N threads '$TS' rounds $R template $TEMPLATE $(date -u +%F)"
"$BENCH_BIN" --n "$N" --prepare --work "$BENCH_WORK" >"$BENCH_WORK/prep_regolith_N$N.log" 2>&1 ||
  { tail -5 "$BENCH_WORK/prep_regolith_N$N.log" >&2; exit 1; }
"$BENCH_BIN" --n "$N" --prepare --prep-threads 2 --clumps "$TEMPLATE" --work "$BENCH_WORK" \
  >"$BENCH_WORK/prep_regolith_N${N}_clumps.log" 2>&1 ||
  { tail -5 "$BENCH_WORK/prep_regolith_N${N}_clumps.log" >&2; exit 1; }
results=$(mktemp)
one() {  # KIND THREADS ROUND
  local args=(--n "$N" --threads "$2" --work "$BENCH_WORK")
  [ "$1" = clumps ] && args+=(--clumps "$TEMPLATE" --fused "${CLUMP_FUSED:-1}")
  local out
  out=$(on_cpu "$2" "$BENCH_BIN" "${args[@]}" 2>&1) || { echo "$out" >&2; exit 1; }
  local ns cpu
  ns=$(echo "$out" | awk '/^ns_per_particle_step/ {print $2}')
  cpu=$(echo "$out" | awk '/^cpu_ns_per_particle_step/ {print $2}')
  echo "$1 T $2 round $3 $(echo "$out" | grep -oE '^engine regolith threads [0-9]+ particles [0-9]+|kinetic_energy_end [0-9.e+-]+|fused_steps [0-9]+|reorders [0-9]+|contacts_per_particle [0-9.]+|cpu_utilisation [0-9.]+|^cpu_ns_per_particle_step [0-9.]+|^ns_per_particle_step [0-9.]+' | sed 's/^engine regolith threads [0-9]* //' | tr '\n' ' ')"
  echo "$1 $2 $3 $ns $cpu" >>"$results"
}
for ((r = 0; r < R; r++)); do
  for T in $TS; do
    if ((r % 2 == 0)); then one spheres "$T" "$r"; one clumps "$T" "$r"; else one clumps "$T" "$r"; one spheres "$T" "$r"; fi
  done
done
echo "summary: ns per sphere-step, medians of $R (clumps / spheres: ratio of medians, median of pair ratios);"
echo "         wall: elapsed time, cpu: CPU time of all threads (what a busy machine disturbs less)"
for T in $TS; do for F in 4 5; do
  awk -v T="$T" -v F="$F" '
    function median(a, n,   i, j, t) {
      for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    $2 == T && $1 == "spheres" { s[$3] = $F }
    $2 == T && $1 == "clumps" { c[$3] = $F }
    END {
      n = 0
      for (r in s) if (r in c) { n++; S[n] = s[r]; C[n] = c[r]; Q[n] = c[r] / s[r] }
      ms = median(S, n); mc = median(C, n)
      printf "threads %s %s spheres %.2f clumps %.2f ratio_of_medians %.3f median_pair_ratio %.3f\n", T, F == 4 ? "wall" : "cpu ", ms, mc, mc / ms, median(Q, n)
    }' "$results"
done; done
rm -f "$results"
