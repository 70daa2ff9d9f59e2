#!/bin/bash
# Campaign back ends on this single node: Slurm's overhead per run against local processes, and
# a 49-run campaign's wall time both ways. Not a timed test (the numbers depend on the machine
# and on what else runs on it).
#
#   nice -n 10 bench/campaign_bench.sh [BIN_DIR] [RESULT_FILE]
#     BIN_DIR      holds regolith_triaxial (default build/devel/lib/regolith)
#     RESULT_FILE  default bench/results/campaign_<yyyymmdd>.txt
#
# The runs are TINY triaxial tests (test/slurm/tiny_triaxial.yaml: a few hundred spheres, 0.5 %
# axial strain, about a CPU second each), so the overhead is large against them; a production run
# of minutes to hours hides it. Both back ends run two at a time (local: --processes 2; Slurm: a
# node of all the machine's CPUs, one CPU per task). Measured:
#   - one run alone: local wall, Slurm wall (submission to accepted result): the latency a
#     campaign pays once per round of submissions;
#   - 49 runs (tiny_triaxial.yaml at 49 confining stresses): local wall, Slurm wall, and
#     (Slurm - local) / 49, Slurm's overhead per run when runs are queued behind each other;
#   - that the 49 results agree bit for bit between the back ends (wall-clock lines aside).
# Needs root (it starts its own single-node Slurm as the Slurm test does: test/slurm/slurm_local.sh).
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN_DIR=${1:-$ROOT/build/devel/lib/regolith}
OUT=${2:-$ROOT/bench/results/campaign_$(date -u +%Y%m%d).txt}
TOOL="$BIN_DIR/regolith_triaxial"
CONFIG="$ROOT/test/slurm/tiny_triaxial.yaml"
[ -x "$TOOL" ] || { echo "no $TOOL" >&2; exit 1; }
WORK=$(mktemp -d "${TMPDIR:-/tmp}/regolith_campaign_bench_XXXXXX")
. "$ROOT/test/slurm/slurm_local.sh"
trap 'slurm_local_stop "$WORK"; rm -rf "$WORK"' EXIT
slurm_local_start "$WORK" || { echo "$SLURM_LOCAL_ERROR" >&2; exit 1; }
export OMP_NUM_THREADS=1

now() { date +%s.%N; }
timed() {  # timed NAME CMD...: runs CMD, prints its seconds (empty when it failed)
  local name=$1 t0 t1
  shift
  t0=$(now)
  "$@" >"$WORK/$name.log" 2>&1 || { echo "$name failed: $(tail -3 "$WORK/$name.log")" >&2; return 1; }
  t1=$(now)
  echo "$t1 - $t0" | bc -l
}
count() { ls "$1"/regolith_triaxial_*/results/run_*.yaml 2>/dev/null | wc -l; }
run() {  # run NAME STRESSES [flags]
  local name=$1 stresses=$2
  shift 2
  "$TOOL" "$CONFIG" --confining "$stresses" --campaign-dir "$WORK/$name" --quiet "$@"
}
stresses49=$(seq -s, 5000 250 17000)
answer() {
  local f
  for f in "$1"/regolith_triaxial_*/results/run_*.yaml; do grep -v -e wall_time -e '^# end of result' "$f"; done
}

{
  echo "# bench/campaign_bench.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc --all) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "# command: nice -n 10 bench/campaign_bench.sh $BIN_DIR"
  echo "# TINY runs (test/slurm/tiny_triaxial.yaml, about 1 CPU s each); two at a time on both back ends;"
  echo "# Slurm 22.05 single node started by the script (test/slurm/slurm_local.sh), poll interval 0.5 s"
  one_local=$(timed one_local run one_local 10000 --processes 2) || exit 1
  one_slurm=$(timed one_slurm run one_slurm 10000 --backend slurm --slurm-poll 0.5) || exit 1
  printf "one run:  local %.2f s, slurm %.2f s, slurm latency %.2f s\n" "$one_local" "$one_slurm" \
    "$(echo "$one_slurm - $one_local" | bc -l)"
  many_local=$(timed many_local run many_local "$stresses49" --processes 2) || exit 1
  many_slurm=$(timed many_slurm run many_slurm "$stresses49" --backend slurm --slurm-poll 0.5) || exit 1
  [ "$(count "$WORK/many_local")" = 49 ] && [ "$(count "$WORK/many_slurm")" = 49 ] || { echo "not 49 results" >&2; exit 1; }
  printf "49 runs:  local %.1f s, slurm %.1f s, slurm overhead per run %.3f s (%.1f %%)\n" "$many_local" \
    "$many_slurm" "$(echo "($many_slurm - $many_local) / 49" | bc -l)" \
    "$(echo "100 * ($many_slurm - $many_local) / $many_local" | bc -l)"
  if diff <(answer "$WORK/many_local") <(answer "$WORK/many_slurm") >/dev/null; then
    echo "49 results: local and slurm agree bit for bit (wall-clock lines aside)"
  else
    echo "49 results: local and slurm DIFFER"
  fi
} | tee "$OUT"
