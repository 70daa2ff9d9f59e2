#!/bin/bash
# Seed 002's own model (config/protocols/triaxial_seed002.yaml) through the triaxial protocol:
# Table 2 (confining 6.25, 12.5, 25 kPa) and Table 3 (friction 0.20 / 0.35 / 0.40 and a looser
# sample at 25 kPa), then the side-by-side tables (compare.py) in OUT/tables.md.
#
#   bench/seed002/run.sh OUT [D_SCALE]
#
# D_SCALE (default 5): grain diameters times this (1-1.5 mm -> 5-7.5 mm, 2,513 spheres in the
# paper's 140 x 70 mm sample instead of its 40,980); the linear law's K = E d keeps the contact
# stiffness per unit grain size, the bond's per-area stiffness and strengths are unchanged.
# Environment: BIN (default build/devel/lib/regolith), PROCESSES (default 2).
set -euo pipefail
out=${1:?usage: run.sh OUT [D_SCALE]}
scale=${2:-5}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
B=${BIN:-$root/build/devel/lib/regolith}
P=${PROCESSES:-2}
C=$root/config/protocols/triaxial_seed002.yaml
mkdir -p "$out"
# prep_friction 0: the sample is consolidated frictionless (densest), the paper's porosity 0.38
# lies near that limit for spheres of 1-1.5 mm
common="$C --set d_scale=$scale --set prep_friction=0 --processes $P --threads 1 --quiet"
log() { echo "$(date -u +%FT%TZ) $*" | tee -a "$out/commands.txt"; }
log "$B/regolith_triaxial $common --confining 6250,12500,25000 --out $out/table2"
"$B/regolith_triaxial" $common --confining 6250,12500,25000 --out "$out/table2" > "$out/table2.log" 2>&1
log "$B/regolith_triaxial $common --confining 25000 --sweep friction=0.20,0.35,0.40 --out $out/table3_friction"
"$B/regolith_triaxial" $common --confining 25000 --sweep friction=0.20,0.35,0.40 --out "$out/table3_friction" > "$out/table3_friction.log" 2>&1
# a looser sample: consolidated with friction (the protocol reaches the porosity its
# preparation friction gives; the target is reported beside what was reached)
loose="$C --set d_scale=$scale --set prep_friction=0.6 --set porosity=0.42 --processes $P --threads 1 --quiet"
log "$B/regolith_triaxial $loose --confining 25000 --out $out/table3_loose"
"$B/regolith_triaxial" $loose --confining 25000 --out "$out/table3_loose" > "$out/table3_loose.log" 2>&1
log "done"
/usr/bin/python3 "$root/bench/seed002/compare.py" "$out" > "$out/tables.md"
cat "$out/tables.md"
