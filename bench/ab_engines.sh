#!/bin/bash
# Two builds of regolith on the reference problem, interleaved (the machine is noisy):
#   bench/ab_engines.sh BASE_DIR NEW_DIR N THREADS [ROUNDS=2]
# Each DIR holds a copy of a build's regolith_bench and libregolith_core.so (the binary's RUNPATH
# names its build folder; LD_LIBRARY_PATH=DIR makes it load the copy beside it), e.g.
#   mkdir -p /tmp/a && cp build/devel/lib/regolith/regolith_bench build/devel/lib/libregolith_core.so /tmp/a
# Prints, per run, the end kinetic energy (the same bits when a change keeps them), fused steps,
# prediction misses, CPU utilisation and ns per particle-step. Columns are cached under
# $BENCH_WORK (default /tmp/regolith-bench); the first run of an N settles it (untimed).
# BENCH_CPU=C pins the one-thread runs to CPU C (the vCPUs of this VM differ in speed).
set -eo pipefail
A=${1:?usage: ab_engines.sh BASE_DIR NEW_DIR N THREADS [ROUNDS]} B=${2:?new dir} N=${3:?N} T=${4:?threads} R=${5:-2}
export BENCH_WORK=${BENCH_WORK:-/tmp/regolith-bench}
mkdir -p "$BENCH_WORK"
for d in "$A" "$B"; do
  [ -x "$d/regolith_bench" ] && [ -f "$d/libregolith_core.so" ] || { echo "$d: needs regolith_bench and libregolith_core.so" >&2; exit 2; }
done
LD_LIBRARY_PATH=$A "$A/regolith_bench" --n "$N" --prepare --work "$BENCH_WORK" >/dev/null
for ((r = 0; r < R; r++)); do
  for d in "$A" "$B"; do
    tag=base; [ "$d" = "$B" ] && tag=new
    pin=()
    [ -n "$BENCH_CPU" ] && [ "$T" = 1 ] && pin=(taskset -c "$BENCH_CPU")
    out=$(LD_LIBRARY_PATH=$d "${pin[@]}" "$d/regolith_bench" --n "$N" --threads "$T" --work "$BENCH_WORK" 2>&1)
    echo "$tag N $N T $T $(echo "$out" | grep -oE 'ns_per_particle_step [0-9.]+|kinetic_energy_end [0-9.e+-]+|fused_steps [0-9]+|prediction_misses [0-9]+|cpu_utilisation [0-9.]+' | tr '\n' ' ')"
  done
done
