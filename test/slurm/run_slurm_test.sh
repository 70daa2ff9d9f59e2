#!/bin/bash
# Campaigns on a real single-node Slurm that this script starts itself (ctest slurm_campaign).
#
#   test/slurm/run_slurm_test.sh BIN_DIR      (BIN_DIR holds regolith_triaxial and regolith_wheel)
#
# It writes a slurm.conf for this host into a temporary folder, starts munged (own socket),
# slurmctld and slurmd (own ports), and with a campaign of three tiny triaxial runs
# (tiny_triaxial.yaml at three confining stresses, about a CPU second each) checks that:
#   1. the campaign on Slurm gives the same result files as the local back end, bit for bit
#      (every line but the wall-clock times);
#   2. an array task killed mid-run with `scancel --signal=KILL` is resubmitted (a second
#      submission in slurm/submissions.txt) and the answer is unchanged;
#   3. the campaign stopped mid-way (SIGTERM to the runner: it cancels its jobs, exits 4) and
#      resumed (--resume) runs only the missing runs and gives the same answer;
#   4. a wheel slip sweep of two slips (regolith_wheel --sweep on tiny_bed.yaml, an 8 mm wheel,
#      0.045 s each) gives on Slurm the result files it gives locally, bit for bit.
# A missing Slurm or munge is a failure, not a skip. The daemons are stopped at the end,
# whatever happens (by the pids in their pid files). Needs root (the daemons run as root, munged
# as the munge user).
set -u
BIN_DIR=${1:?usage: run_slurm_test.sh BIN_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
TOOL="$BIN_DIR/regolith_triaxial"
CONFIG="$HERE/tiny_triaxial.yaml"
STRESSES=5000,10000,20000
NRUNS=3
T0=$(date +%s)

fail() { echo "FAIL: $*" >&2; exit 1; }
note() { echo "[$(( $(date +%s) - T0 )) s] $*"; }

for c in munged slurmctld slurmd sbatch squeue scancel sinfo scontrol; do
  command -v "$c" >/dev/null || fail "$c not found: install slurm-wlm and munge (scripts/install_deps.sh)"
done
[ -x "$TOOL" ] || fail "$TOOL is not built"
WHEEL="$BIN_DIR/regolith_wheel"
[ -x "$WHEEL" ] || fail "$WHEEL is not built"
[ "$(id -u)" = 0 ] || fail "the test starts slurmctld / slurmd as root and munged as munge: run it as root"
id munge >/dev/null 2>&1 || fail "no munge user (install munge)"

WORK=$(mktemp -d "${TMPDIR:-/tmp}/regolith_slurm_XXXXXX")
. "$HERE/slurm_local.sh"
RUNNER=""
cleanup() {
  # a campaign runner still in the background (a check failed while it ran): stop it first
  if [ -n "$RUNNER" ] && kill -0 "$RUNNER" 2>/dev/null; then
    kill -TERM "$RUNNER" 2>/dev/null
    for _ in $(seq 20); do kill -0 "$RUNNER" 2>/dev/null || break; sleep 0.25; done
    kill -9 "$RUNNER" 2>/dev/null
  fi
  slurm_local_stop "$WORK"
  [ -n "${KEEP_SLURM_TEST:-}" ] && { echo "kept $WORK"; return; }
  rm -rf "$WORK"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
slurm_local_start "$WORK" || fail "$SLURM_LOCAL_ERROR"
note "Slurm up: $(sinfo -h -o '%P %D %T %C')"

export OMP_NUM_THREADS=1
campaign() {  # campaign DIR [more flags]: the three runs as one campaign
  local dir=$1
  shift
  "$TOOL" "$CONFIG" --confining $STRESSES --campaign-dir "$dir" --quiet "$@"
}
results_of() { ls "$1"/regolith_triaxial_*/results/run_*.yaml 2>/dev/null; }
# the answer of a campaign: its accepted result files without the wall-clock lines (and without
# the end line, whose body hash covers them)
answer() {
  local f
  for f in $(results_of "$1"); do
    echo "== $(basename "$f")"
    grep -v -e wall_time -e '^# end of result' "$f"
  done
}
same_answer() {  # same_answer DIR_A DIR_B WHAT
  [ "$(results_of "$2" | wc -l)" = $NRUNS ] || fail "$3: $(results_of "$2" | wc -l) of $NRUNS results in $2"
  diff <(answer "$1") <(answer "$2") >"$WORK/diff.txt" || fail "$3 differs from the local answer: $(head -20 "$WORK/diff.txt")"
  note "$3: the same $NRUNS results, bit for bit"
}

# ---- 0. the local answer
campaign "$WORK/local" --processes 2 || fail "the local campaign failed"
[ "$(results_of "$WORK/local" | wc -l)" = $NRUNS ] || fail "the local campaign has not $NRUNS results"
note "local campaign done"

# ---- 1. the same campaign on Slurm
campaign "$WORK/slurm" --backend slurm --slurm-poll 0.3 --slurm-time 00:05:00 >"$WORK/slurm.log" 2>&1 \
  || fail "the Slurm campaign failed: $(tail -5 "$WORK/slurm.log")"
same_answer "$WORK/local" "$WORK/slurm" "Slurm campaign"

# ---- 2. an array task killed mid-run with scancel --signal=KILL is resubmitted
# (the tool itself in the background, not a shell function: $! must be the runner's pid)
"$TOOL" "$CONFIG" --confining $STRESSES --campaign-dir "$WORK/killed" --quiet --backend slurm --slurm-poll 0.3 \
  >"$WORK/killed.log" 2>&1 &
RUNNER=$!
killed=""
for _ in $(seq 400); do
  sub=$(ls "$WORK"/killed/regolith_triaxial_*/slurm/submissions.txt 2>/dev/null | head -1)
  if [ -n "$sub" ]; then
    d=$(dirname "$(dirname "$sub")")
    job=$(awk 'NR == 1 {print $1}' "$sub")
    # a task that has printed progress and written no result yet is running its simulation (one
    # whose result is written but whose exit status is not, killed then, is rightly adopted)
    for i in $(seq 0 $((NRUNS - 1))); do
      id=$(sed -n "$((i + 1))p" "$d/slurm/ids.txt")
      if grep -q PROGRESS "$d/logs/$id.$job.out" 2>/dev/null && [ ! -e "$d/attempts/$id.$job.exit" ] &&
        [ ! -e "$d/attempts/$id.$job.yaml" ]; then
        scancel --signal=KILL "${job}_$i" && killed="${job}_$i" && break
      fi
    done
  fi
  [ -n "$killed" ] && break
  kill -0 $RUNNER 2>/dev/null || break
  sleep 0.1
done
[ -n "$killed" ] || { kill $RUNNER 2>/dev/null; wait $RUNNER; fail "found no running array task to kill"; }
note "killed array task $killed with scancel --signal=KILL"
wait $RUNNER || fail "the campaign with a killed task failed: $(tail -5 "$WORK/killed.log")"
nsub=$(wc -l <"$sub")
[ "$nsub" -ge 2 ] || fail "the killed task was not resubmitted ($(cat "$sub"))"
grep -q "^[0-9]* 2 ${killed#*_}\$" "$sub" || fail "the resubmission is not the killed run's second attempt: $(cat "$sub")"
same_answer "$WORK/local" "$WORK/killed" "campaign with a killed task (resubmitted: $(tail -1 "$sub"))"

# ---- 3. stopped mid-way, then resumed
"$TOOL" "$CONFIG" --confining $STRESSES --campaign-dir "$WORK/resumed" --quiet --backend slurm --slurm-poll 0.3 \
  --slurm-max-concurrent 1 >"$WORK/stop.log" 2>&1 &
RUNNER=$!
for _ in $(seq 600); do
  [ "$(results_of "$WORK/resumed" | wc -l)" -ge 1 ] && break
  kill -0 $RUNNER 2>/dev/null || break
  sleep 0.1
done
kill -TERM $RUNNER
wait $RUNNER
rc=$?
before=$(results_of "$WORK/resumed" | wc -l)
[ $rc = 4 ] || fail "the stopped campaign exited $rc, not 4 (stopped): $(tail -3 "$WORK/stop.log")"
[ "$before" -ge 1 ] && [ "$before" -lt $NRUNS ] || fail "stopped with $before of $NRUNS results"
grep -q "resume it" "$WORK/stop.log" || fail "the stopped campaign does not say how to resume: $(tail -3 "$WORK/stop.log")"
for _ in $(seq 50); do [ -z "$(squeue -h)" ] && break; sleep 0.2; done
[ -z "$(squeue -h)" ] || fail "the stopped campaign left jobs in the queue: $(squeue -h)"
note "stopped with $before of $NRUNS results (exit 4, its jobs cancelled)"
d=$(dirname "$(dirname "$(results_of "$WORK/resumed" | head -1)")")
lines_before=$(wc -l <"$d/slurm/submissions.txt")
kept=$(for f in "$d"/results/run_*.yaml; do grep -n -x "$(basename "$f" .yaml)" "$d/slurm/ids.txt" | cut -d: -f1; done)
campaign "$WORK/resumed" --backend slurm --slurm-poll 0.3 --resume >"$WORK/resume.log" 2>&1 \
  || fail "the resumed campaign failed: $(tail -5 "$WORK/resume.log")"
# the resume submits no run whose result was kept (a missing run whose cancelled attempt had
# already written its result and exit status is adopted instead of resubmitted)
resub=$(tail -n +$((lines_before + 1)) "$d/slurm/submissions.txt" | awk '{print $3}' | tr ',' '\n' | sort -u)
for k in $kept; do
  echo "$resub" | grep -q -x "$((k - 1))" && fail "the resume re-ran kept run index $((k - 1))"
done
resubmitted=$(echo "$resub" | grep -c .)
[ "$resubmitted" -le $((NRUNS - before)) ] || fail "the resume ran $resubmitted runs for $((NRUNS - before)) missing"
same_answer "$WORK/local" "$WORK/resumed" "stopped and resumed campaign ($before kept, $resubmitted run)"

# ---- 4. a wheel slip sweep: each slip one run, the same bits on Slurm as locally. The local
# sweep prepares the bed (saved in its --out); the Slurm sweep runs on that saved bed. The
# result files are compared without their campaign header (its configuration hash covers the
# --out folder, which differs) and their wall-clock lines.
wheel_sweep() {  # wheel_sweep BED CAMPAIGN_DIR OUT [more flags]
  local bed=$1 dir=$2 out=$3
  shift 3
  "$WHEEL" --bed "$bed" --sweep 0.1,0.4 --radius 0.008 --width 0.012 --wheel-mass 0.05 --mount-mass 0.05 \
    --omega 3 --sink-time 0.02 --ramp-time 0.005 --drive-time 0.02 --sample-interval 0.002 --vtk-every 0 \
    --campaign-dir "$dir" --out "$out" --quiet "$@"
}
wheel_answer() {
  local f
  for f in $(ls "$1"/regolith_wheel_*/results/run_*.yaml 2>/dev/null); do
    echo "== $(basename "$f")"
    grep -v -e wall -e '^# end of result' -e '^# regolith campaign result' "$f"
  done
}
wheel_sweep "$HERE/tiny_bed.yaml" "$WORK/wheel_local" "$WORK/wheel_local_out" --processes 2 >"$WORK/wheel_local.log" 2>&1 \
  || fail "the local wheel sweep failed: $(tail -5 "$WORK/wheel_local.log")"
wheel_sweep "$WORK/wheel_local_out/bed/bed.yaml" "$WORK/wheel_slurm" "$WORK/wheel_slurm_out" --backend slurm \
  --slurm-poll 0.3 --slurm-time 00:05:00 >"$WORK/wheel_slurm.log" 2>&1 \
  || fail "the Slurm wheel sweep failed: $(tail -5 "$WORK/wheel_slurm.log")"
[ "$(wheel_answer "$WORK/wheel_slurm" | grep -c '^== ')" = 2 ] || fail "the Slurm wheel sweep has not 2 results"
diff <(wheel_answer "$WORK/wheel_local") <(wheel_answer "$WORK/wheel_slurm") >"$WORK/wheel_diff.txt" \
  || fail "the Slurm wheel sweep differs from the local one: $(head -20 "$WORK/wheel_diff.txt")"
grep -q "id: slip_p0_40" "$WORK/wheel_slurm_out/manifest.yaml" || fail "the Slurm wheel sweep wrote no recording set"
note "wheel slip sweep on Slurm: the same 2 results as locally, bit for bit"

note "all Slurm campaign checks passed"
exit 0
