#!/bin/bash
# The reference benchmark (shared/bench/liggghts/README.md) with regolith:
#   bench/reference.sh N THREADS
# Builds regolith_bench if needed, settles the column once (cached as
# $BENCH_WORK/regolith_col_N<N>.bin), then times 4000 steps after 1000 warm-up steps.
# Prints per-step time, contacts per particle, peak memory per particle and, last,
# `particle_steps_per_s <value>`. Environment: BENCH_WORK (default /tmp/regolith-bench),
# BUILD_DIR (default $BENCH_WORK/build), REGOLITH_BENCH (use this binary), BENCH_NO_BUILD=1.
set -eo pipefail
N=${1:?usage: reference.sh N THREADS} T=${2:?usage: reference.sh N THREADS}
source "$(dirname "$0")/common.sh"
ensure_bench_binary
# settle first (once per N, 1 thread; cached) so that the timed run measures only itself
"$BENCH_BIN" --n "$N" --prepare --work "$BENCH_WORK" >"$BENCH_WORK/prep_regolith_N$N.log" 2>&1 ||
  { tail -5 "$BENCH_WORK/prep_regolith_N$N.log" >&2; exit 1; }
exec "$BENCH_BIN" --n "$N" --threads "$T" --work "$BENCH_WORK"
