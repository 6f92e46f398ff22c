#!/usr/bin/env bash
# A one-node Slurm cluster of Debian's slurm-wlm and munge, private to a
# directory and bound to loopback: its own munge key and socket, its own
# slurm.conf and spool, ports of its own, so that it disturbs no Slurm or munge
# already on the machine. For tests and for trying deploy/slurm/remps.sbatch.
#
#   local_cluster.sh start DIR [PORT]   starts munged, slurmctld and slurmd;
#                                       waits (bounded) until the node is idle
#   local_cluster.sh stop DIR           stops what start started
#
# While it runs, point Slurm's commands at it with
#   export SLURM_CONF=DIR/slurm.conf
# Needs root (slurmd launches jobs as their users).
set -euo pipefail
usage() { echo "usage: local_cluster.sh start|stop DIR [PORT]" >&2; exit 2; }
fail() { echo "local_cluster: $*" >&2; exit 1; }
[ $# -ge 2 ] || usage
command=$1 dir=$2 port=${3:-16817}

stop() {
  local name pid
  for name in slurmd slurmctld munged; do
    [ -f "$dir/$name.pid" ] || continue
    pid=$(cat "$dir/$name.pid")
    kill "$pid" 2> /dev/null || true
    for _ in $(seq 100); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
    rm -f "$dir/$name.pid"
  done
}

# A second start in the same directory would overwrite the first cluster's
# pid files and leave its daemons running after stop: refused.
refuse_if_running() {
  local name pid
  for name in munged slurmctld slurmd; do
    [ -f "$dir/$name.pid" ] || continue
    pid=$(cat "$dir/$name.pid" 2> /dev/null || true)
    if [[ "$pid" =~ ^[0-9]+$ ]] && kill -0 "$pid" 2> /dev/null; then
      fail "a cluster already runs in $dir ($name, pid $pid); 'local_cluster.sh stop $dir' first"
    fi
    rm -f "$dir/$name.pid" # left by a cluster that died
  done
}

start() {
  [ "$(id -u)" -eq 0 ] || fail "needs root"
  local tool
  for tool in munged slurmctld slurmd sinfo; do
    command -v "$tool" > /dev/null ||
      fail "$tool is missing (deploy/install_deps.sh installs slurm-wlm and munge)"
  done
  mkdir -p "$dir"/{munge,spool/ctld,spool/d,log}
  chmod 700 "$dir/munge"
  dir=$(cd "$dir" && pwd)
  # munged refuses a key others can read and a socket directory others can write.
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --force --socket="$dir/munge/socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/seed" ||
    fail "munged did not start (see $dir/log/munged.log)"
  local host cpus
  host=$(hostname)
  # Eight task slots per core: remps's roles wait on each other and on the
  # network far more than they compute, and the documented
  # `sbatch --ntasks=K+1 remps.sbatch ...` must start on a 2-core node
  # (with CPUs=2 a job of 3 tasks pends forever, "PartitionConfig").
  # config_overrides makes slurmd take this count instead of the hardware's.
  cpus=$((8 * $(nproc)))
  cat > "$dir/slurm.conf" <<CONF
ClusterName=remps-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
StateSaveLocation=$dir/spool/ctld
SlurmdSpoolDir=$dir/spool/d
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ReturnToService=2
MpiDefault=none
SlurmdParameters=config_overrides
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=remps Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:4
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start (see $dir/log/slurmctld.log)"
  slurmd -f "$SLURM_CONF" -N "$host" || fail "slurmd did not start (see $dir/log/slurmd.log)"
  for _ in $(seq 300); do
    if grep -qx idle <<< "$(sinfo -h -o %t 2> /dev/null)"; then
      echo "local_cluster: node $host idle; export SLURM_CONF=$SLURM_CONF"
      return 0
    fi
    sleep 0.1
  done
  fail "the node did not become idle within 30 s (see $dir/log/)"
}

case "$command" in
  start)
    refuse_if_running # before the trap: a refusal stops nothing
    trap stop EXIT    # a start that fails half-way leaves nothing running
    start
    trap - EXIT
    ;;
  stop) stop ;;
  *) usage ;;
esac
