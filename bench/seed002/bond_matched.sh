#!/bin/bash
# Seed 002's Table 2 with the other reading of its bond stiffness: a parallel bond as stiff as the
# contact it cements (k-bar = k_n / A, A = pi R^2 with R the smaller grain's radius, at the mean
# grain: 1e8 N/m / (pi 0.625^2 mm^2) = 8.15e13 Pa/m at the paper's scale, 1 / D_SCALE of that when
# the grains are D_SCALE times larger, since k_n = E d / 2 grows as d and A as d^2).
#
#   bench/seed002/bond_matched.sh OUT [D_SCALE]     (writes OUT/table2_bond_matched; then compare.py OUT)
#
# Environment: BIN (default build/devel/lib/regolith), PROCESSES (default 2).
set -euo pipefail
out=${1:?usage: bond_matched.sh OUT [D_SCALE]}
scale=${2:-5}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
B=${BIN:-$root/build/devel/lib/regolith}
P=${PROCESSES:-2}
C=$root/config/protocols/triaxial_seed002.yaml
kn=$(/usr/bin/python3 -c "import math; print('%.4g' % (1e8 / (math.pi * 0.625e-3 ** 2) / $scale))")
ks=$(/usr/bin/python3 -c "print('%.4g' % (0.85 * $kn))")
mkdir -p "$out"
args="$C --set d_scale=$scale --set prep_friction=0 --set bond_normal_stiffness=$kn --set bond_shear_stiffness=$ks \
  --processes $P --threads 1 --quiet --confining 6250,12500,25000 --out $out/table2_bond_matched"
echo "$(date -u +%FT%TZ) $B/regolith_triaxial $args" | tee -a "$out/commands.txt"
"$B/regolith_triaxial" $args > "$out/table2_bond_matched.log" 2>&1
echo "$(date -u +%FT%TZ) done" | tee -a "$out/commands.txt"
/usr/bin/python3 "$root/bench/seed002/compare.py" "$out" > "$out/tables.md"
cat "$out/tables.md"
