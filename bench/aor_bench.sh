#!/bin/bash
# Angle-of-repose benchmark: wall time of
#   1. one default AoR test (config/protocols/aor.yaml: seed 001 funnel, 3000 x 1.5 mm spheres),
#   2. a 9-run factorial (friction 0.2, 0.35, 0.5 x rolling_friction 0.01, 0.08, 0.15, seed 000's
#      3 x 3 design) through run_angle_of_repose_batch on 2 processes (regolith_aor --grid),
#   3. the default test at 1000, 2000 and 4000 particles (scaling with particle count),
# then a table, and an extrapolation to seed 001's 19,514 particles (Table 3, 1.5 mm).
#
#   bench/aor_bench.sh [--build DIR] [--out DIR] [--threads T] [--processes P]
#                      [--skip-default] [--skip-factorial] [--skip-scaling] [--counts "1000 2000 4000"]
#                      [--factorial-particles N]   (default: the config's count)
#                      [--set name=value ...]   (passed to every run, e.g. --set run.max_time=5)
#
# Each run uses T OpenMP threads (default 1: on a shared machine a second thread per run mostly
# waits at barriers). Results (result YAML, tables) go to --out (default /tmp/regolith_aor_bench).
set -eo pipefail
export PATH=/usr/bin:/bin:$PATH

here="$(cd "$(dirname "$0")/.." && pwd)"
build="${REGOLITH_BUILD:-}"
out=/tmp/regolith_aor_bench
threads=1
processes=2
counts="1000 2000 4000"
do_default=1
do_factorial=1
do_scaling=1
fact_n=""
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --processes) processes="$2"; shift 2 ;;
    --counts) counts="$2"; shift 2 ;;
    --skip-default) do_default=0; shift ;;
    --skip-factorial) do_factorial=0; shift ;;
    --factorial-particles) fact_n="$2"; shift 2 ;;
    --skip-scaling) do_scaling=0; shift ;;
    --set) extra+=(--set "$2"); shift 2 ;;
    -h|--help) sed -n 2,17p "$0"; exit 0 ;;
    *) echo "aor_bench: unknown argument $1" >&2; exit 1 ;;
  esac
done

tool=""
for cand in "${REGOLITH_BIN_DIR:+$REGOLITH_BIN_DIR/regolith_aor}" \
            ${build:+"$build/devel/lib/regolith/regolith_aor" "$build/bin/regolith_aor"} \
            "$here/build/devel/lib/regolith/regolith_aor"; do
  if [ -n "$cand" ] && [ -x "$cand" ]; then tool="$cand"; break; fi
done
if [ -z "$tool" ]; then
  echo "aor_bench: regolith_aor not found; build it (cmake --build BUILD --target regolith_aor) and pass --build BUILD" >&2
  exit 1
fi
mkdir -p "$out"
echo "aor_bench: $tool, output in $out, $threads thread(s) per run, $(nproc) CPUs, load: $(cut -d' ' -f1-3 /proc/loadavg)"

now() { date +%s.%N; }
# value KEY FILE: a top-level scalar of a result YAML
value() { sed -n "s/^$1: *//p" "$2" | head -1 | tr -d '"'; }
metric() { sed -n "s/^  $1: *//p" "$2" | head -1; }

rows=()
single() {  # single LABEL N
  local label="$1" n="$2" res="$out/result_$1.yaml" t0 t1 wall
  t0=$(now)
  if ! /usr/bin/time -o "$out/time_$label.txt" -f "%U %S" \
       "$tool" --threads "$threads" --set particles="$n" "${extra[@]}" --quiet --result-file "$res" \
       > "$out/log_$label.txt" 2>&1; then
    echo "aor_bench: run $label failed: $(tail -3 "$out/log_$label.txt")" >&2
  fi
  t1=$(now)
  local cpu
  cpu=$(tail -1 "$out/time_$label.txt" 2>/dev/null | awk '{ printf "%.1f", $1 + $2 }')
  wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
  local steps sim angle pile
  steps=$(value steps "$res"); sim=$(value simulated_time "$res"); angle=$(value angle_deg "$res")
  pile=$(value particles "$res")
  local psps
  psps=$(awk -v n="$n" -v s="${steps:-0}" -v w="$wall" 'BEGIN { printf "%.4g", (w > 0 ? n * s / w : 0) }')
  rows+=("$(printf '%-16s %7s %9.2f %9s %9.3f %9.1f %9s %12.3g %9s' "$label" "$n" "${angle:-0}" "${pile:-0}" "${sim:-0}" "$wall" "$cpu" "$psps" "${steps:-0}")")
  echo "  $label: N=$n angle=$angle deg sim=$sim s wall=$wall s cpu=$cpu s"
}

def_n=$("$tool" --print-config "${extra[@]}" | sed -n 's/^  count: *//p' | head -1)
if [ "$do_default" = 1 ]; then
  echo "== 1. default AoR test"
  single default "$def_n"
fi

if [ "$do_factorial" = 1 ]; then
  fact_n="${fact_n:-$def_n}"
  echo "== 2. 3 x 3 factorial through the batch runner, $processes processes, $fact_n particles each"
  t0=$(now)
  "$tool" --threads "$threads" --set particles="$fact_n" "${extra[@]}" --grid friction=0.2,0.35,0.5 --grid rolling_friction=0.01,0.08,0.15 \
    --processes "$processes" --table-file "$out/factorial.csv" --quiet > "$out/factorial.txt" 2>&1 || true
  t1=$(now)
  fact_wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
  cat "$out/factorial.txt"
fi

if [ "$do_scaling" = 1 ]; then
  echo "== 3. scaling with particle count"
  for n in $counts; do single "N$n" "$n"; done
fi

echo
echo "== table ($(date -u +%Y-%m-%dT%H:%MZ), $(nproc) CPUs, $threads thread(s) per run)"
printf '%-16s %7s %9s %9s %9s %9s %9s %12s %9s\n' run N angle_deg in_pile sim_s wall_s cpu_s p_steps/s steps
for r in "${rows[@]}"; do echo "$r"; done
if [ "$do_factorial" = 1 ]; then
  printf 'factorial 3x3 (%s particles each) on %s processes: %.1f s wall (%s)\n' "$fact_n" "$processes" "$fact_wall" "$out/factorial.csv"
fi

# Extrapolation to 19,514 particles: cost ~ N x steps; steps grow with the discharge time, which
# for a fixed funnel grows ~ N (Beverloo: fixed mass flow rate). Fit wall = a N^b on the scaling runs.
if [ "$do_scaling" = 1 ]; then
  for col in 6 7; do
    printf '%s\n' "${rows[@]}" | grep '^N' | awk -v c="$col" '{ if ($c > 0) { n++; x = log($2); y = log($c); sx += x; sy += y; sxx += x*x; sxy += x*y } }
      END { if (n >= 2) { b = (n*sxy - sx*sy) / (n*sxx - sx*sx); a = (sy - b*sx) / n; name = (c == 6 ? "wall_s" : "cpu_s");
            printf "fit %s = %.3g * N^%.2f  ->  N = 19514: %.0f s (%.1f min), extrapolated\n", name, exp(a), b, exp(a)*19514^b, exp(a)*19514^b/60 } }'
  done
fi
