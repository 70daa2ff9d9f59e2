#!/bin/bash
# Seed 002's own model (config/protocols/triaxial_seed002.yaml) through the triaxial protocol, then
# the side-by-side tables (compare.py) in OUT/tables.md.
#
#   bench/seed002/run.sh OUT [D_SCALE] [PARTS]
#
# PARTS (default "table2 table3_friction table3_loose"), each a batch in OUT/<part>:
#   table2                Table 2: confining 6.25, 12.5, 25 kPa
#   table3_friction       Table 3: friction 0.20, 0.35, 0.40 at 25 kPa
#   table3_loose          Table 3: a looser sample at 25 kPa (consolidated with friction 0.6; the
#                         protocol reaches the porosity its preparation gives, reported beside it)
#   table2_bond_matched   Table 2 with the bond as stiff as the contact it cements: k-bar = k_n / A,
#                         A = pi R^2 at the mean grain, 8.15e13 Pa/m at the paper's scale, 1 / D_SCALE
#                         of that when the grains are D_SCALE times larger (k_n = E d / 2 grows as d, A as d^2)
#   table2_bond_friction  Table 2 with the bond's shear strength growing with compression,
#                         phi-bar = 51.55 deg (the text's phi-bar), at 6.25 and 25 kPa
# D_SCALE (default 5): grain diameters times this (1-1.5 mm -> 5-7.5 mm, 2,513 spheres in the
# paper's 140 x 70 mm sample instead of its 40,980); the linear law's K = E d keeps the contact
# stiffness per unit grain size, the bond's per-area stiffness and strengths are unchanged.
# Environment: BIN (default build/devel/lib/regolith), PROCESSES (default 2).
set -euo pipefail
out=${1:?usage: run.sh OUT [D_SCALE] [PARTS]}
scale=${2:-5}
parts=${3:-"table2 table3_friction table3_loose"}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
B=${BIN:-$root/build/devel/lib/regolith}
P=${PROCESSES:-2}
mkdir -p "$out"
# prep_friction 0: the sample is consolidated frictionless (densest), the paper's porosity 0.38
# lies near that limit for spheres of 1-1.5 mm
common="$root/config/protocols/triaxial_seed002.yaml --set d_scale=$scale --processes $P --threads 1 --quiet"
kn=$(/usr/bin/python3 -c "import math; print('%.4g' % (1e8 / (math.pi * 0.625e-3 ** 2) / $scale))")
ks=$(/usr/bin/python3 -c "print('%.4g' % (0.85 * $kn))")
for part in $parts; do
  case $part in
    table2) args="--set prep_friction=0 --confining 6250,12500,25000" ;;
    table3_friction) args="--set prep_friction=0 --confining 25000 --sweep friction=0.20,0.35,0.40" ;;
    table3_loose) args="--set prep_friction=0.6 --set porosity=0.42 --confining 25000" ;;
    table2_bond_matched) args="--set prep_friction=0 --set bond_normal_stiffness=$kn --set bond_shear_stiffness=$ks --confining 6250,12500,25000" ;;
    table2_bond_friction) args="--set prep_friction=0 --set bond_friction_angle_deg=51.55 --confining 6250,25000" ;;
    *) echo "run.sh: unknown part '$part'" >&2; exit 2 ;;
  esac
  echo "$(date -u +%FT%TZ) $B/regolith_triaxial $common $args --out $out/$part" | tee -a "$out/commands.txt"
  "$B/regolith_triaxial" $common $args --out "$out/$part" > "$out/$part.log" 2>&1
done
echo "$(date -u +%FT%TZ) done" | tee -a "$out/commands.txt"
/usr/bin/python3 "$root/bench/seed002/compare.py" "$out" > "$out/tables.md"
cat "$out/tables.md"
