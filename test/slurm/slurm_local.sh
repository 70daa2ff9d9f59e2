# A single-node Slurm of its own in a folder, for tests and benchmarks (sourced, bash):
#
#   . test/slurm/slurm_local.sh
#   slurm_local_start DIR || echo "$SLURM_LOCAL_ERROR"   # exports SLURM_CONF=DIR/slurm.conf
#   ...sbatch / squeue / the campaign runner...
#   slurm_local_stop DIR                                  # by the pids in the daemons' pid files
#
# DIR gets a slurm.conf for this host (ClusterName, SlurmctldHost, ports of its own derived from
# the shell's pid, AuthInfo pointing at DIR's own munged socket so that a munged serving the
# machine is left alone, proctrack/linuxproc, task/none, select/cons_tres with CR_Core, one node
# with this machine's CPUs and half its memory, one default partition), then munged (as the
# munge user, the package's /etc/munge/munge.key), slurmctld and slurmd (as root), and waits for
# the node to be idle. Needs root.

slurm_local_start() {
  local work=$1
  SLURM_LOCAL_ERROR=""
  chmod 755 "$work"
  mkdir -p "$work/munge" "$work/state" "$work/spool" && chown munge: "$work/munge" && chmod 700 "$work/munge"
  if ! runuser -u munge -- munged -f --socket="$work/munge/munge.socket" --pid-file="$work/munge/munged.pid" \
      --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed"; then
    SLURM_LOCAL_ERROR="munged did not start: $(tail -3 "$work/munge/munged.log" 2>/dev/null)"
    return 1
  fi
  local host port mem
  host=$(hostname -s)
  port=$(( 20000 + ($$ % 5000) * 2 ))
  mem=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
  cat >"$work/slurm.conf" <<EOF
ClusterName=regolithtest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmUser=root
SlurmdUser=root
ReturnToService=2
MinJobAge=600
NodeName=$host CPUs=$(nproc --all) RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$work/slurm.conf"
  if ! slurmctld -f "$SLURM_CONF"; then
    SLURM_LOCAL_ERROR="slurmctld did not start: $(tail -5 "$work/slurmctld.log" 2>/dev/null)"
    return 1
  fi
  if ! slurmd -f "$SLURM_CONF"; then
    SLURM_LOCAL_ERROR="slurmd did not start: $(tail -5 "$work/slurmd.log" 2>/dev/null)"
    return 1
  fi
  local _
  for _ in $(seq 60); do
    [ "$(sinfo -h -o %T 2>/dev/null)" = idle ] && return 0
    sleep 0.5
  done
  SLURM_LOCAL_ERROR="the node is not idle: $(sinfo 2>&1); $(tail -5 "$work/slurmd.log" 2>/dev/null)"
  return 1
}

slurm_local_stop() {
  local work=$1 p _
  # this cluster's jobs first (SLURM_CONF names it), so that no slurmstepd outlives the daemons
  [ -s "$work/slurmctld.pid" ] && SLURM_CONF="$work/slurm.conf" scancel --quiet --user="$(id -un)" 2>/dev/null && sleep 0.5
  for p in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$p" ] && kill "$(cat "$p")" 2>/dev/null
  done
  for _ in $(seq 20); do
    local alive=0
    for p in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
      [ -s "$p" ] && kill -0 "$(cat "$p")" 2>/dev/null && alive=1
    done
    [ $alive = 0 ] && return 0
    sleep 0.25
  done
  for p in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$p" ] && kill -9 "$(cat "$p")" 2>/dev/null
  done
  return 0
}
