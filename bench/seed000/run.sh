#!/bin/bash
# Seed 000's own model (config/protocols/aor_seed000.yaml: its four clump shape classes,
# Hertz-Mindlin + JKR, Table 1) through the lifted-funnel angle-of-repose protocol, then the
# side-by-side tables (compare.py, with every pile measured again by remeasure.cpp) in OUT/tables.md.
#
#   bench/seed000/run.sh OUT [PARTS]
#
# PARTS (default "grid gravity"), each a batch in OUT/<part>:
#   grid      the paper's factorial: static friction 0.2-0.5 in steps of 0.1 x rolling friction
#             0.01-0.15 in steps of 0.07 (4 x 3 = 12 runs; the text says 9), at 1 g
#   subset    four of the grid's points: friction 0.2, 0.4, 0.5 at rolling friction 0.01 (the
#             paper's best row) and rolling friction 0.15 at friction 0.4 (OUT/subset_friction,
#             OUT/subset_rolling): both slopes of equation 2 for a third of the grid's cost
#   gravity   the paper's best point (0.4, 0.01) at 1 g and 1/6 g (1.635 m/s^2), packing seeds 1
#             and 2 (OUT/gravity_seed1, _seed2), through a 16 mm outlet (at 1/6 g the 8 mm one clogs)
#   grid_rest the grid's eight points that the subset leaves out (subset + grid_rest = grid)
#   scatter   the best point at packing seeds 2 and 3 (OUT/scatter_seed2, _seed3; seed 1 is the grid's)
# Environment: BIN (default build/devel/lib/regolith), PROCESSES (default 2), SET (extra --set
# arguments for every run, e.g. "--set particles=1000").
set -euo pipefail
out=${1:?usage: run.sh OUT [PARTS]}
parts=${2:-"grid gravity"}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
B=${BIN:-$root/build/devel/lib/regolith}
P=${PROCESSES:-2}
mkdir -p "$out"
cfg="$root/config/protocols/aor_seed000.yaml"
batch() {  # DIR ARGS...: one regolith_aor batch, resumed when its campaign folder is there
  local dir=$1; shift
  mkdir -p "$dir"
  local resume=""
  [ -d "$dir/campaign" ] && resume="--resume"
  echo "$(date -u +%FT%TZ) $B/regolith_aor $cfg ${SET:-} $* --processes $P --campaign-dir $dir/campaign --table-file $dir/runs.csv --out $dir" | tee -a "$out/commands.txt"
  "$B/regolith_aor" "$cfg" ${SET:-} "$@" --processes "$P" --campaign-dir "$dir/campaign" $resume \
    --table-file "$dir/runs.csv" --out "$dir" > "$dir.log" 2>&1 || echo "$dir: some runs failed (see $dir.log)"
}
for part in $parts; do
  case $part in
    grid) batch "$out/grid" --grid friction=0.2,0.3,0.4,0.5 --grid rolling_friction=0.01,0.08,0.15 ;;
    subset)
      batch "$out/subset_friction" --grid friction=0.4,0.2,0.5 --grid rolling_friction=0.01
      batch "$out/subset_rolling" --grid friction=0.4 --grid rolling_friction=0.15 ;;
    gravity)  # a 16 mm outlet: at 1/6 g the cohesive clumps arch over the 8 mm one
      for s in 1 2; do
        batch "$out/gravity_seed$s" --set run.seed=$s --set geometry.funnel_outlet_diameter=0.016 --grid gravity=9.81,1.635
      done ;;
    scatter)  # the best point again at packing seeds 2 and 3: how far one pile's angle scatters
      for s in 2 3; do batch "$out/scatter_seed$s" --set run.seed=$s --grid friction=0.4; done ;;
    grid_rest)  # the grid's points that the subset leaves out
      batch "$out/grid_rest_friction" --grid friction=0.3 --grid rolling_friction=0.01,0.08,0.15
      batch "$out/grid_rest_rolling" --grid friction=0.2,0.4,0.5 --grid rolling_friction=0.08
      batch "$out/grid_rest_corners" --grid friction=0.2,0.5 --grid rolling_friction=0.15 ;;
    *) echo "run.sh: unknown part '$part'" >&2; exit 2 ;;
  esac
done
echo "$(date -u +%FT%TZ) done" | tee -a "$out/commands.txt"
# every pile measured again with half-d50 radial bins (remeasure.cpp: the piles are ~10 d50 wide)
lib=$(cd "$B/.." && pwd)
g++ -O2 -std=gnu++17 -I"$root/src/core" -isystem /usr/include/eigen3 "$root/bench/seed000/remeasure.cpp" \
  -o "$out/remeasure" -L"$lib" -lregolith_core -Wl,-rpath,"$lib"
REMEASURE="$out/remeasure" /usr/bin/python3 "$root/bench/seed000/compare.py" "$out" > "$out/tables.md"
cat "$out/tables.md"
