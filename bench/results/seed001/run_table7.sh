#!/bin/bash
# Simulates rows of seed 001's Table 7 (test/data/calibration/seed001_table7.csv, printed order,
# 1-based) with config/protocols/aor.yaml (the ISO funnel; EXTRA can change the method and the
# crop) at a reduced particle count, one process at a time, 4 s simulated at most. Each row sets
# the six particle-particle parameters of the table; the walls keep Table 2's values. Adhesion is
# the weight-fraction reading (doc/contact_models.md). doc/seed001.md has the commands used.
#   [THREADS=T] [EXTRA="--set key=value ..."] bench/results/seed001/run_table7.sh BUILD OUT PARTICLES ROW [ROW ...]
# Writes OUT/row_NN/{cmd.txt,log.txt,time.txt,result.yaml,...} and appends to OUT/runs.csv.
set -u
extra=(${EXTRA:-})   # more --set arguments for every run, e.g. EXTRA="--set method=funnel_lifted"
threads=${THREADS:-2}   # OpenMP threads per run (at most 2 here)
build=$1; out=$2; n=$3; shift 3
here=$(cd "$(dirname "$0")/../../.." && pwd)
table=$here/test/data/calibration/seed001_table7.csv
mkdir -p "$out"
[ -f "$out/runs.csv" ] || echo "row,threads,friction,adhesive_distance_m,force_fraction,restitution,rolling_friction,tangential_stiffness_ratio,paper_aor_deg,aor_deg,aor_std_deg,particles_in_pile,simulated_time_s,wall_s,cpu_s,status" > "$out/runs.csv"
for row in "$@"; do
  line=$(sed -n "$((row + 1))p" "$table")
  IFS=, read -r f da ff e fr rk paper <<<"$line"
  d=$(printf "%s/row_%02d" "$out" "$row")
  rm -rf "$d"; mkdir -p "$d"
  cmd=("$build/devel/lib/regolith/regolith_aor" "$here/config/protocols/aor.yaml"
       --set particles.count="$n" --set run.threads="$threads" --set run.max_time=4
       --set contact.adhesion=weight_fraction
       --set friction="$f" --set adhesive_distance="$da" --set adhesive_force_fraction="$ff"
       --set restitution="$e" --set rolling_friction="$fr" --set tangential_stiffness_ratio="$rk"
       "${extra[@]}" --result-file "$d/result.yaml" --quiet --out "$d")
  printf '%q ' nice -n 5 /usr/bin/time -v "${cmd[@]}" > "$d/cmd.txt"; echo >> "$d/cmd.txt"
  nice -n 5 /usr/bin/time -v -o "$d/time.txt" "${cmd[@]}" > "$d/log.txt" 2>&1
  rc=$?
  rm -rf "$d/vtk"
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/{n=split($2,a,":"); s=0; for(i=1;i<=n;i++) s=s*60+a[i]; print s}' "$d/time.txt")
  cpu=$(awk -F': ' '/User time/{u=$2} /System time/{s=$2} END{print u+s}' "$d/time.txt")
  a=$(awk '/^angle_of_repose_deg/{print $2}' "$d/log.txt"); sd=$(awk '/^angle_of_repose_std_deg/{print $2}' "$d/log.txt")
  pile=$(awk '/^particles_in_pile/{print $2}' "$d/log.txt"); st=$(awk '/^simulated_time_s/{print $2}' "$d/log.txt")
  status=ok; [ $rc -eq 0 ] || status="failed rc=$rc: $(grep -m1 'error' "$d/log.txt" | tr ',' ';' | cut -c1-160)"
  echo "$row,$threads,$f,$da,$ff,$e,$fr,$rk,$paper,${a:-},${sd:-},${pile:-},${st:-},$wall,$cpu,$status" >> "$out/runs.csv"
  echo "row $row: paper $paper, ours ${a:-none} (wall $wall s, cpu $cpu s) $status"
done
