#!/usr/bin/env bash
# scripts/slurm-local.sh -- a real one-node Slurm cluster on this machine, without systemd,
# for the cluster test of `cosim sweep` (tests/test_sweep_slurm.py).
#
#   bash scripts/slurm-local.sh start DIR   # install if missing, start, wait until the node is idle
#   bash scripts/slurm-local.sh stop DIR    # stop the daemons this script started (by their PIDs)
#
# Everything lives in DIR (created): slurm.conf, the munge socket and key, state, logs, and
# DIR/pids (the PIDs of munged, slurmctld, slurmd) and DIR/env (`export SLURM_CONF=...`,
# to be sourced before sbatch/squeue). Nothing outside DIR is changed, except installing the
# Debian packages slurmctld, slurmd, slurm-client and munge when they are missing (needs root).
# The daemons listen on ports of their own (SLURM_LOCAL_PORT, default 16817 and 16818), so
# they do not meet a cluster already on the machine.
set -euo pipefail

cmd="${1:-}"
dir="${2:-}"
[[ -n "$cmd" && -n "$dir" ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
log() { printf 'slurm-local: %s\n' "$*" >&2; }

stop() {
    [[ -f "$dir/pids" ]] || return 0
    # slurmd first (it runs the jobs), then the controller, then munge
    for pid in $(tac "$dir/pids"); do
        kill "$pid" 2>/dev/null || true
    done
    for pid in $(cat "$dir/pids"); do
        for _ in $(seq 50); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.1
        done
        kill -9 "$pid" 2>/dev/null || true
    done
    rm -f "$dir/pids"
}

if [[ "$cmd" == stop ]]; then
    stop
    exit 0
fi
[[ "$cmd" == start ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[[ "$(id -u)" -eq 0 ]] || { log "needs root (the daemons run as root, munged as munge)"; exit 1; }

need=()
for p in slurmctld slurmd sbatch munged; do
    command -v "$p" >/dev/null 2>&1 || [[ -x "/usr/sbin/$p" ]] || need+=("$p")
done
if ((${#need[@]})); then
    log "installing slurmctld slurmd slurm-client munge (missing: ${need[*]})"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >&2
    apt-get install -y -q --no-install-recommends slurmctld slurmd slurm-client munge >&2
fi
PATH="/usr/sbin:$PATH"

mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
chmod 755 "$dir"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
# munged refuses keys and sockets in directories others may write to
chown munge:munge "$dir/munge"
chmod 711 "$dir/munge"
if [[ ! -f "$dir/munge/munge.key" ]]; then
    head -c 1024 /dev/urandom > "$dir/munge/munge.key"
    chown munge:munge "$dir/munge/munge.key"
    chmod 400 "$dir/munge/munge.key"
fi
: > "$dir/pids"
if ! setpriv --reuid=munge --regid=munge --init-groups test -x "$dir/munge"; then
    log "the munge user cannot reach $dir (a parent directory is closed to it): use a directory such as /tmp/NAME"
    exit 1
fi

# setpriv execs (no fork): $! is munged's own PID
setpriv --reuid=munge --regid=munge --init-groups munged --foreground --force \
    --key-file="$dir/munge/munge.key" \
    --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" \
    --seed-file="$dir/munge/munged.seed" \
    --log-file="$dir/munge/munged.log" > "$dir/log/munged.out" 2>&1 &
echo $! >> "$dir/pids"

port="${SLURM_LOCAL_PORT:-16817}"
host="$(hostname -s)"
cpus="$(nproc)"
mem="$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)"
cat > "$dir/slurm.conf" <<EOF
ClusterName=cosimlocal
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
echo "export SLURM_CONF=$dir/slurm.conf" > "$dir/env"
export SLURM_CONF="$dir/slurm.conf"

for _ in $(seq 100); do
    [[ -S "$dir/munge/munge.socket" ]] && break
    sleep 0.1
done
[[ -S "$dir/munge/munge.socket" ]] || { log "munged did not start: $(tail -3 "$dir/log/munged.out" "$dir/munge/munged.log" 2>/dev/null)"; stop; exit 1; }

slurmctld -D -i -f "$dir/slurm.conf" > "$dir/log/slurmctld.out" 2>&1 &
echo $! >> "$dir/pids"
slurmd -D -f "$dir/slurm.conf" -N "$host" > "$dir/log/slurmd.out" 2>&1 &
echo $! >> "$dir/pids"

# up when the node is idle (about 15 s)
for _ in $(seq 120); do
    state="$(sinfo -h -N -o '%T' 2>/dev/null | head -1 || true)"
    if [[ "$state" == idle* ]]; then
        log "one-node cluster up on $host ($cpus CPUs): source $dir/env"
        exit 0
    fi
    sleep 0.5
done
log "the node did not become idle (state: ${state:-none}); logs:"
tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
stop
exit 1
