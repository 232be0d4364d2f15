#!/bin/bash
# slurm-cluster.sh start DIR | stop DIR: a one-host Slurm cluster (munge, slurmctld, slurmd as
# root) whose every file lives in DIR: key, sockets, state, spool, logs, pids and slurm.conf.
# Nothing outside DIR is written. "start" writes DIR/env (source it: SLURM_CONF) and returns
# when sinfo shows the node idle; "stop" ends the three daemons by their pid files and waits
# for them. The node has this host's real core count and memory, SelectType cons_tres.
set -eu
cmd=$1 dir=$(realpath -m "$2")

stop() {
  local p pid i
  for p in slurmd slurmctld munged; do
    [ -f "$dir/$p.pid" ] || continue
    pid=$(cat "$dir/$p.pid")
    kill "$pid" 2>/dev/null || true
    for i in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$dir/$p.pid"
  done
}

if [ "$cmd" = stop ]; then
  stop
  exit 0
fi
[ "$cmd" = start ] || { echo "usage: slurm-cluster.sh start|stop DIR" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "slurm-cluster.sh: must run as root (slurmd does)" >&2; exit 2; }
for b in munged slurmctld slurmd sinfo; do
  command -v "$b" >/dev/null || { echo "slurm-cluster.sh: $b is missing (pipeline/install-deps.sh slurm)" >&2; exit 2; }
done

mkdir -p "$dir"/{munge,run,state,spool,log}
p=$(dirname "$dir")
while [ "$p" != / ]; do
  [ "$(( $(stat -c %a "$p") % 2 ))" -eq 1 ] || { echo "slurm-cluster.sh: munged needs $p to be searchable by all (chmod o+x)" >&2; exit 2; }
  p=$(dirname "$p")
done
# munge: its own key (mode 600 in a mode-700 folder), socket (in a folder all may enter, as
# munged requires), pid, log and seed files; no system munged is touched
chmod 755 "$dir" "$dir/run"
chmod 700 "$dir/munge"
head -c 1024 /dev/urandom >"$dir/munge/munge.key"
chmod 600 "$dir/munge/munge.key"
munged --socket="$dir/run/munge.socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munge.seed"

# Free ports for this cluster, so that two of them (or a system Slurm) never collide.
port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
host=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
cat >"$dir/slurm.conf" <<EOF
# one-host cluster written by pipeline/slurm-cluster.sh
ClusterName=fibnet
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$(port)
SlurmdPort=$(port)
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/run/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
echo "export SLURM_CONF=$dir/slurm.conf" >"$dir/env"
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for i in $(seq 100); do
  if [ "$(sinfo -h -o %T 2>/dev/null)" = idle ]; then
    echo "slurm-cluster: node $host idle ($cpus cores, $mem MB) after $((i / 10)).$((i % 10)) s; SLURM_CONF=$SLURM_CONF" >&2
    exit 0
  fi
  sleep 0.1
done
echo "slurm-cluster: the node did not become idle; logs in $dir/log" >&2
stop
exit 1
