#!/bin/bash
# Triaxial benchmark: wall and CPU time, steps and particle-steps per second of
#   1. tiny     the unit test's sample (35 x 70 mm, ~300 spheres of 5-7.5 mm), sheared to 2 %,
#   2. bonded   the same with parallel bonds (the force-hook path: kick after the hooks),
#   3. membrane the same with the pressure membrane (a second hook),
#   4. default  config/protocols/triaxial.yaml (140 x 70 mm, ~2,600 spheres), sheared to 0.5 %
#               (skip with --skip-default: on a loaded machine it takes minutes),
# each one process with T OpenMP threads, run one after the other, then a table. The preparation
# phases (fill, expansion, compaction, consolidation) are in the times; their share is printed.
#
#   bench/triaxial_bench.sh [--build DIR] [--out DIR] [--threads T] [--skip-default] [--set name=value ...]
#
# Results (result YAML, logs, table.txt) go to --out (default /tmp/regolith_triaxial_bench).
set -eo pipefail
export PATH=/usr/bin:/bin:$PATH

here="$(cd "$(dirname "$0")/.." && pwd)"
build="${REGOLITH_BUILD:-}"
out=/tmp/regolith_triaxial_bench
threads=1
do_default=1
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --skip-default) do_default=0; shift ;;
    --set) extra+=(--set "$2"); shift 2 ;;
    -h|--help) sed -n 2,15p "$0"; exit 0 ;;
    *) echo "triaxial_bench: unknown argument $1" >&2; exit 1 ;;
  esac
done

tool=""
for cand in "${REGOLITH_BIN_DIR:+$REGOLITH_BIN_DIR/regolith_triaxial}" \
            ${build:+"$build/devel/lib/regolith/regolith_triaxial" "$build/bin/regolith_triaxial"} \
            /work/build_triax/devel/lib/regolith/regolith_triaxial "$here/build/devel/lib/regolith/regolith_triaxial"; do
  if [ -n "$cand" ] && [ -x "$cand" ]; then tool="$cand"; break; fi
done
if [ -z "$tool" ]; then
  echo "triaxial_bench: regolith_triaxial not found; build it and pass --build BUILD" >&2
  exit 1
fi
mkdir -p "$out"
echo "triaxial_bench: $tool, output in $out, $threads thread(s), $(nproc) CPUs, load: $(cut -d' ' -f1-3 /proc/loadavg)"

now() { date +%s.%N; }
value() { sed -n "s/^$1: *//p" "$2" | head -1 | tr -d '"'; }

tiny=(--set diameter=0.035 --set height=0.07 --set porosity=0.40 --set max_axial_strain=0.02
      --set shear.output_strain_interval=0.002 --set shear.residual_strain_window=0.01)
bond=(--set contact.bond=parallel_bond --set bond_normal_stiffness=4e9 --set bond_shear_stiffness=2e9
      --set bond_radius_multiplier=0.5 --set bond_normal_strength=1e5 --set bond_shear_strength=1e5)

rows=()
run() {  # run LABEL ARGS...
  local label="$1"; shift
  local res="$out/result_$label.yaml" t0 t1
  t0=$(now)
  if ! /usr/bin/time -o "$out/time_$label.txt" -f "%U %S" \
       "$tool" --single --threads "$threads" "$@" "${extra[@]}" --quiet --result-file "$res" \
       > "$out/log_$label.txt" 2>&1; then
    echo "triaxial_bench: run $label failed: $(tail -3 "$out/log_$label.txt")" >&2
  fi
  t1=$(now)
  local cpu wall steps n sim q
  cpu=$(tail -1 "$out/time_$label.txt" 2>/dev/null | awk '{ printf "%.1f", $1 + $2 }')
  wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  steps=$(value steps "$res"); n=$(value particles "$res"); sim=$(value simulated_time "$res")
  q=$(value peak_deviatoric_stress "$res")
  local mps
  mps=$(awk -v s="$steps" -v n="$n" -v c="$cpu" 'BEGIN { if (c > 0) printf "%.2f", s * n / c / 1e6; else print "-" }')
  rows+=("$(printf '%-9s %6s %8s %9s %8s %8s %10s %12s' "$label" "$n" "$steps" "$sim" "$wall" "$cpu" "$mps" "$q")")
  echo "${rows[-1]}"
}

header=$(printf '%-9s %6s %8s %9s %8s %8s %10s %12s' label N steps sim_s wall_s cpu_s Mpst/cpu_s peak_q_Pa)
echo "$header"
run tiny "${tiny[@]}"
run bonded "${tiny[@]}" "${bond[@]}"
run membrane "${tiny[@]}" --set confinement.lateral=pressure_membrane
if [ "$do_default" = 1 ]; then
  run default --set max_axial_strain=0.005 --set shear.residual_strain_window=0.002
fi
{
  echo "triaxial_bench $(date -u +%FT%TZ) $(nproc) CPUs, load $(cut -d' ' -f1-3 /proc/loadavg), $threads thread(s)"
  echo "$header"
  printf '%s\n' "${rows[@]}"
  echo "Mpst/cpu_s: million particle-steps per CPU second (user + system), all phases included"
} | tee "$out/table.txt" > /dev/null
echo "table: $out/table.txt"
