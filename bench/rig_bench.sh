#!/bin/bash
# Single-wheel rig benchmark through ROS: where the wall time of a rig run on a saved bed goes
# (the DEM's substeps, the exchange across the terrain / wheel seam, Bullet, the wheel node's
# publishing), with the terrain and wheel nodes as two processes and as one
# (wheel_terrain_in_process_node), in turn in one invocation.
#   bench/rig_bench.sh BED_YAML [MODES]        (MODES default "two_process in_process")
# For each mode: a ROS master on its own port, `roslaunch regolith wheel.launch bed_file:=BED`
# with a wheel of RADIUS m (default 0.05) and WIDTH m (0.04) at slip 0.2, a sink of SINK s
# (default 0.03), a ramp of RAMP s (0.01) and a drive of DRIVE s (0.05) of simulated time; the node
# runs the rig once at start-up and logs the run's wall time and its shares, which this script
# prints with the share the coupling and ROS add to the DEM: (wall - DEM) / DEM.
# Environment: BUILD_DIR (default build), ROS_PORT (11631), GRAVITY (earth), RADIUS, WIDTH, SINK,
# RAMP, DRIVE, LIMIT (wall-clock seconds per mode, default 3600).
# Writes its lines to stdout; keep them:
#   bench/rig_bench.sh $BENCH_WORK/bed_N50000/bed.yaml > bench/results/rig_$(date -u +%Y%m%d).txt 2>&1
set -eo pipefail
export PATH=/usr/bin:/bin:$PATH   # Debian's python3 (roslaunch)
here=$(cd "$(dirname "$0")/.." && pwd)
bed=${1:?usage: bench/rig_bench.sh BED_YAML [MODES]}
bed=$(cd "$(dirname "$bed")" && pwd)/$(basename "$bed")
[ -f "$bed" ] || { echo "rig_bench: $bed: no such bed file (prepare one with regolith_bed)" >&2; exit 1; }
modes=${2:-"two_process in_process"}
build=${BUILD_DIR:-$here/build}
port=${ROS_PORT:-11631}
limit=${LIMIT:-3600}
set +u
# shellcheck disable=SC1091
source "$build/devel/setup.bash"
export ROS_MASTER_URI=http://localhost:$port
export OMP_WAIT_POLICY=passive
work=$(mktemp -d)
export ROS_HOME=$work/ros_home
# (a script's background jobs ignore SIGINT: stop them with SIGTERM)
stop() { for p in "$@"; do kill -TERM "$p" 2>/dev/null || true; done; for p in "$@"; do wait "$p" 2>/dev/null || true; done; }
trap 'stop $launch_pid $core_pid; rm -rf "$work"' EXIT
particles=$(awk '/^stats:/{s=1} s&&/^  particles:/{print $2; exit}' "$bed")
echo "# rig_bench.sh $(basename "$(dirname "$bed")")/$(basename "$bed") ($particles grains); $(date -u +%Y-%m-%dT%H:%M:%SZ); commit $(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo '?')"
echo "# host: $(nproc) CPUs; load average $(cut -d' ' -f1-3 /proc/loadavg)"
roscore -p "$port" >"$work/roscore.log" 2>&1 &
core_pid=$!
for _ in $(seq 1 100); do rosparam list >/dev/null 2>&1 && break; sleep 0.3; done
for mode in $modes; do
  inproc=false; [ "$mode" = in_process ] && inproc=true
  args=(bed_file:="$bed" in_process:=$inproc gravity:="${GRAVITY:-earth}" slip:=0.2 radius:="${RADIUS:-0.05}"
        width:="${WIDTH:-0.04}" sink_time:="${SINK:-0.03}" ramp_time:="${RAMP:-0.01}" drive_time:="${DRIVE:-0.05}")
  echo "## $mode: roslaunch regolith wheel.launch ${args[*]/$bed/BED}"
  # (stdbuf: the nodes inherit line-buffered output, so the log shows the line when it is written)
  stdbuf -oL -eL roslaunch regolith wheel.launch "${args[@]}" >"$work/$mode.log" 2>&1 &
  launch_pid=$!
  t0=$(date +%s)
  line=""
  while kill -0 $launch_pid 2>/dev/null && [ $(( $(date +%s) - t0 )) -lt "$limit" ]; do
    line=$(grep -m1 "rig run " "$work/$mode.log" || true)
    [ -n "$line" ] && break
    sleep 2
  done
  stop $launch_pid
  if [ -z "$line" ]; then
    echo "$mode: no rig run line within $limit s; the launch's last lines:"
    tail -15 "$work/$mode.log"
    continue
  fi
  line=$(echo "$line" | sed 's/\x1b\[[0-9;]*m//g')   # the log's colour codes
  echo "$line" | sed 's/^.*wheel_contact_node: //'
  # wall W s: DEM D s, exchange E s (P %), Bullet B s, ROS R s; the run simulates sink + ramp + drive
  echo "$line" | SIM="$(python3 -c "print(${SINK:-0.03} + ${RAMP:-0.01} + ${DRIVE:-0.05})")" python3 -c '
import os, re, sys
s = sys.stdin.read()
v = dict((k, float(x)) for k, x in re.findall(r"(wall|DEM|exchange|Bullet|ROS) ([-0-9.eE+]+) s", s))
w, d, sim = v["wall"], v["DEM"], float(os.environ["SIM"])
print("shares of the wall time: DEM %.2f %%, exchange %.3f %%, Bullet %.3f %%, ROS %.3f %%; coupling and ROS add %.2f %% to the DEM"
      % (100 * d / w, 100 * v["exchange"] / w, 100 * v["Bullet"] / w, 100 * v["ROS"] / w, 100 * (w - d) / d))
print("simulated %.3g s in %.1f s of wall time: %.0f s of wall time per simulated second" % (sim, w, w / sim))'
done
echo "# done $(date -u +%Y-%m-%dT%H:%M:%SZ); load average $(cut -d' ' -f1-3 /proc/loadavg)"
