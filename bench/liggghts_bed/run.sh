#!/bin/bash
# A soil bed against the reference problem, regolith against LIGGGHTS 3.8, side by side:
#   bench/liggghts_bed/run.sh [N=20000] [ROUNDS=3] [P=2]
# The bed: config/beds/default.yaml's pluviated bin (2.5-3.5 mm grains, 30 mm deep, 2.5 : 1, as
# bench/bed_bench.sh sizes it for about N grains) with the reference problem's contact law
# (reference_law.yaml: Hertz-Mindlin, EPSD2 rolling 0.3, E = 45 MPa), prepared once by
# regolith_bed; its grains (positions, sizes, velocities, spins) go to LIGGGHTS as a data file
# (vtp_to_data.py), walled by five planes with the same law (in.bed_run). Each round runs, in
# turn and alternating which engine goes first, the bed in both engines (regolith_bed --load
# --steps; LIGGGHTS warms up 1000 steps, its springs starting from zero, then times 2000) and the
# reference problem in both (regolith_bench, shared/bench/liggghts/run.sh) at the bed's grain count,
# on P threads / MPI processes. Prints every run in particle-steps per second and, per problem,
# the median of each engine and their ratio (> 1: regolith faster), and each engine's bed against
# its own reference problem.
# Environment: BUILD_DIR (regolith's build, default build), BENCH_WORK (default /tmp/regolith-bench),
# LIGGGHTS_DIR (default ../shared/bench/liggghts), LIGGGHTS_SKIN (default 0.00075 m, a quarter of the grains' d50: the faster of 0.75 and 1.5 mm for LIGGGHTS on this bed).
set -eo pipefail
N=${1:-20000} R=${2:-3} P=${3:-2}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
source "$root/bench/common.sh"
BIN=${BUILD_DIR:-$root/build}/devel/lib/regolith
LDIR=${LIGGGHTS_DIR:-$root/../shared/bench/liggghts}
SKIN=${LIGGGHTS_SKIN:-0.00075}
for b in regolith_bed regolith_bench; do [ -x "$BIN/$b" ] || { echo "needs $BIN/$b (build first)" >&2; exit 2; }; done
command -v liggghts >/dev/null && command -v mpirun >/dev/null ||
  { echo "needs liggghts and mpirun (apt-get install -y liggghts)" >&2; exit 2; }
[ -f "$LDIR/mat_A.in" ] || { echo "LIGGGHTS_DIR $LDIR has no mat_A.in" >&2; exit 2; }
MPI="mpirun --allow-run-as-root --bind-to none --oversubscribe"
read -r L W <<<"$(python3 -c "import math; v=$N*1.453e-8/0.53/0.03; w=math.sqrt(v/2.5); print(f'{2.5*w:.4f} {w:.4f}')")"
OUT=$BENCH_WORK/refbed_N$N
echo "# liggghts_bed/run.sh N $N rounds $R P $P; $(date -u +%Y-%m-%dT%H:%M:%SZ); commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?'); load $(cut -d' ' -f1-3 /proc/loadavg)"
if [ ! -f "$OUT/bed.yaml" ]; then
  "$BIN/regolith_bed" --config "$root/config/beds/default.yaml" --set material="$here/reference_law.yaml" \
    --set bin.length=$L --set bin.width=$W --set bin.depth=0.03 --set threads=$P --out "$OUT" --quiet > "$OUT.prep.log" 2>&1 ||
    { tail -5 "$OUT.prep.log" >&2; exit 1; }
fi
NB=$(awk '/^stats:/{s=1} s&&/^  particles:/{print $2; exit}' "$OUT/bed.yaml")
DT=$(awk '/^  time_step:/{print $2; exit}' "$OUT/bed.yaml")
echo "# bed: $OUT/bed.yaml, $NB grains in $L x $W x 0.03 m, dt $DT s; LIGGGHTS skin $SKIN m"
[ -f "$OUT/liggghts.data" ] || python3 "$here/vtp_to_data.py" "$OUT/particles.vtp" 2900 -0.002 $(python3 -c "print($L+0.002)") \
  $(python3 -c "print(-$W/2-0.002, $W/2+0.002)") 0 0.08 "$OUT/liggghts.data" >/dev/null
"$BIN/regolith_bench" --n "$NB" --prepare --work "$BENCH_WORK" > "$BENCH_WORK/prep_ref_N$NB.log" 2>&1
[ -f "$BENCH_WORK/col_N$NB.restart" ] || "$LDIR/run.sh" "$NB" "$P" > /dev/null
one() {  # engine problem -> particle-steps per second
  local log=$BENCH_WORK/refbed_$1_$2.log
  case $1/$2 in
    regolith/bed) OMP_WAIT_POLICY=passive "$BIN/regolith_bed" --load "$OUT/bed.yaml" --steps 2000 --quiet > "$log" 2>&1
       awk '/stepped/ {for (i=1;i<=NF;i++) if ($i=="steps") s=$(i-1); for (i=1;i<=NF;i++) if ($i=="grains") g=$(i-1);
            for (i=1;i<=NF;i++) if ($i=="in") t=$(i+1); printf "%.4e\n", s*g/t}' "$log" ;;
    liggghts/bed) (cd "$BENCH_WORK" && $MPI -np "$P" liggghts -in "$here/in.bed_run" -var bdir "$LDIR" -var data "$OUT/liggghts.data" \
         -var L "$L" -var W "$W" -var dt "$DT" -var skin "$SKIN" -log "$log" > "$log.out" 2>&1)
       python3 - "$log" <<'PY'
import re, sys
w = open(sys.argv[1], errors="replace").read().split("BENCH_WINDOW_START", 1)[1]
m = re.search(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", w)
print(f"{int(m.group(4)) * int(m.group(3)) / float(m.group(1)):.4e}")
PY
       ;;
    regolith/reference) "$BIN/regolith_bench" --n "$NB" --threads "$P" --work "$BENCH_WORK" > "$log" 2>&1; pps_of "$log" ;;
    liggghts/reference) "$LDIR/run.sh" "$NB" "$P" > "$log" 2>&1; pps_of "$log" ;;
  esac
}
res=$(mktemp)
for ((k = 0; k < R; k++)); do
  for prob in bed reference; do
    if ((k % 2 == 0)); then a=$(one regolith $prob); b=$(one liggghts $prob); else b=$(one liggghts $prob); a=$(one regolith $prob); fi
    echo "round $k $prob regolith $a liggghts $b" | tee -a "$res"
  done
done
python3 - "$res" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
med = {}
for prob in ("bed", "reference"):
    for eng, col in (("regolith", 4), ("liggghts", 6)):
        med[prob, eng] = statistics.median(float(r[col]) for r in rows if r[2] == prob)
    print(f"{prob}: median particle-steps/s regolith {med[prob, 'regolith']:.4e} liggghts {med[prob, 'liggghts']:.4e} "
          f"ratio regolith/liggghts {med[prob, 'regolith'] / med[prob, 'liggghts']:.2f}")
for prob in ("bed", "reference"):
    pr = sorted(float(r[4]) / float(r[6]) for r in rows if r[2] == prob)
    print(f"{prob}: per-round ratios regolith/liggghts {' '.join(f'{x:.2f}' for x in pr)}, median {statistics.median(pr):.2f}")
for eng in ("regolith", "liggghts"):
    print(f"{eng}: bed / reference speed {med['bed', eng] / med['reference', eng]:.2f}")
PY
echo "# done $(date -u +%Y-%m-%dT%H:%M:%SZ); load $(cut -d' ' -f1-3 /proc/loadavg)"
