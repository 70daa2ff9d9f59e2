# Shared by the bench scripts (sourced). Finds or builds regolith_bench; sets BENCH_WORK.
export PATH=/usr/bin:/bin:$PATH   # Debian's python3/cmake first (shared/PLATFORM.md, pitfall 1)
bench_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export BENCH_WORK=${BENCH_WORK:-/tmp/regolith-bench}
mkdir -p "$BENCH_WORK"
BUILD_DIR=${BUILD_DIR:-$BENCH_WORK/build}
LIGGGHTS_RUN=${LIGGGHTS_RUN:-$bench_root/../shared/bench/liggghts/run.sh}

find_bench_binary() {
  for b in "$BUILD_DIR/devel/lib/regolith/regolith_bench" "$BUILD_DIR/bin/regolith_bench"; do
    [ -x "$b" ] && { echo "$b"; return 0; }
  done
  return 1
}

# Builds (Release, -O3 -march=native from CMakeLists.txt) unless REGOLITH_BENCH names a binary.
ensure_bench_binary() {
  if [ -n "$REGOLITH_BENCH" ]; then BENCH_BIN=$REGOLITH_BENCH; return; fi
  if [ -z "$BENCH_NO_BUILD" ] || ! find_bench_binary >/dev/null; then
    cmake -S "$bench_root" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >"$BENCH_WORK/cmake.log" 2>&1 ||
      { tail -20 "$BENCH_WORK/cmake.log" >&2; exit 1; }
    cmake --build "$BUILD_DIR" -j"$(nproc)" --target regolith_bench >"$BENCH_WORK/build.log" 2>&1 ||
      { grep -m20 -E "error|Error" "$BENCH_WORK/build.log" >&2; exit 1; }
  fi
  BENCH_BIN=$(find_bench_binary) || { echo "regolith_bench not built" >&2; exit 1; }
}

# value of `particle_steps_per_s` in a log (last one)
pps_of() { awk '/^particle_steps_per_s/ {v=$2} END {print v}' "$1"; }

# BENCH_CPU=C pins every one-thread (one-process) run to CPU C with taskset, LIGGGHTS' too; runs
# on more threads stay unpinned. On this VM the two vCPUs differ in speed by up to 30 %, and
# which one an unpinned one-thread run lands on was most of the "bimodal" spread of unpinned
# runs (bench/README.md, "pinned runs"). Empty (the default): unpinned.
on_cpu() {  # THREADS CMD...: runs CMD, pinned when BENCH_CPU is set and THREADS is 1
  local t=$1
  shift
  if [ -n "$BENCH_CPU" ] && [ "$t" = 1 ]; then taskset -c "$BENCH_CPU" "$@"; else "$@"; fi
}
require_cpu() {  # NAME VALUE: exits 2 unless VALUE is a CPU number of this machine and taskset exists
  command -v taskset >/dev/null || { echo "$1 needs taskset (util-linux)" >&2; exit 2; }
  [[ "$2" =~ ^[0-9]+$ ]] && (($2 < $(nproc))) || { echo "$1: '$2' is not a CPU number below $(nproc)" >&2; exit 2; }
}
[ -z "$BENCH_CPU" ] || require_cpu BENCH_CPU "$BENCH_CPU"
