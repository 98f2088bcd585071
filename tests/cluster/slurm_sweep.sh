#!/usr/bin/env bash
# Live test of the Slurm scripts on a one-node cluster started here: munged,
# slurmctld and slurmd run from a generated slurm.conf in a temporary directory
# (own munge key and socket, free ports on 127.0.0.1, no systemd, nothing under
# /etc touched). The array sweep is submitted with scripts/slurm/submit-sweep.sh,
# and its merged runs.csv and summary.csv must equal a local run's, timing aside.
# Every daemon started here is stopped by its PID on exit, whatever happens.
#
#   tests/cluster/slurm_sweep.sh [STWO_BINARY]     (default build/stwo; run as root)
#   KEEP_TMP=1 keeps the temporary directory (configs, logs) for inspection.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
stwo=$(realpath "${1:-$root/build/stwo}")
python=/usr/bin/python3
[ -x "$python" ] || python=python3
wait_s=${STWO_SLURM_WAIT_S:-90}
[ -x "$stwo" ] || { echo "slurm_sweep: no stwo binary at $stwo (run make build)" >&2; exit 1; }
for tool in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" >/dev/null || { echo "slurm_sweep: $tool is missing (apt-get install slurm-wlm munge)" >&2; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { echo "slurm_sweep: needs root (slurmd runs jobs as their submitter)" >&2; exit 1; }

tmp=$(mktemp -d /tmp/stwo-slurm-XXXXXX)
chmod 700 "$tmp"
daemon_pids=()
array_job="" merge_job=""
log() { echo "slurm_sweep: $*" >&2; }

stop_all() {
  local status=$?
  set +e
  if [ $status -ne 0 ]; then
    log "FAILED (status $status); logs follow"
    for f in "$tmp"/log/*.log "$tmp"/runs/logs/*.out; do
      [ -f "$f" ] && { echo "---- $f"; tail -n 25 "$f"; }
    done >&2
  fi
  # Jobs first, so no slurmstepd outlives the cluster.
  if [ $status -ne 0 ] && [ -n "$array_job$merge_job" ] && [ ${#daemon_pids[@]} -gt 0 ]; then
    scancel $array_job $merge_job 2>/dev/null
    for _ in $(seq 20); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.5; done
  fi
  local i pid
  for ((i = ${#daemon_pids[@]} - 1; i >= 0; i--)); do
    pid=${daemon_pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -0 "$pid" 2>/dev/null && { log "PID $pid ignored SIGTERM; killing it"; kill -KILL "$pid"; }
    wait "$pid" 2>/dev/null
  done
  if [ "${KEEP_TMP:-0}" = 1 ]; then log "kept $tmp"; else rm -rf "$tmp"; fi
  exit $status
}
trap stop_all EXIT
trap 'exit 130' INT TERM

# Waits up to $1 seconds for the command after it to succeed.
wait_for() {
  local seconds=$1
  shift
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $deadline ] || return 1
    sleep 0.5
  done
}

mkdir -p "$tmp"/{munge,state,spool,log,run}
chmod 700 "$tmp/munge"

# munge: own key, socket, pid and seed files.
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
sock="$tmp/munge/munge.socket"
munged --foreground --force --socket="$sock" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/log/munged.log" >"$tmp/log/munged.stderr.log" 2>&1 &
daemon_pids+=($!)
wait_for 10 test -S "$sock" || { log "munged did not create $sock"; exit 1; }
echo probe | munge --socket="$sock" | unmunge --socket="$sock" >/dev/null || { log "munge round trip failed"; exit 1; }

# Two free TCP ports on 127.0.0.1 (the kernel picks them).
read -r ctld_port slurmd_port < <("$python" - <<'PY'
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks:
    s.bind(("127.0.0.1", 0))
print(*(s.getsockname()[1] for s in socks))
PY
)

host=$(hostname -s)
# The node as slurmd sees it (real CPU count, sockets, memory).
node_line=$(slurmd -C | head -n 1)
cat >"$tmp/slurm.conf" <<CONF
ClusterName=stwotest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
MinJobAge=600
KillWait=5
SlurmctldTimeout=30
SlurmdTimeout=30
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
log "cluster $host: ${node_line#NodeName=* }; ports $ctld_port, $slurmd_port; $tmp"

slurmctld -D -i -f "$SLURM_CONF" >"$tmp/log/slurmctld.stderr.log" 2>&1 &
daemon_pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$host" >"$tmp/log/slurmd.stderr.log" 2>&1 &
daemon_pids+=($!)
node_idle() { [ "$(sinfo -h -n "$host" -o %t 2>/dev/null)" = idle ]; }
wait_for 30 node_idle || { log "node $host did not become idle: $(sinfo 2>&1 | tr '\n' ' ')"; exit 1; }
log "node $host idle"

# A small sweep: 2 values x 2 seeds = 4 jobs, 2 methods, over 3 array tasks.
sweep_args=(--uavs 20 --vary rate_mbps=500,1000 --seeds 2 --methods vanilla,stwo)
cpus=$(( $(nproc) >= 2 ? 2 : 1 ))
read -r array_job merge_job < <("$root/scripts/slurm/submit-sweep.sh" --tasks 3 --cpus "$cpus" \
  --stwo "$stwo" --out "$tmp/runs" -- "${sweep_args[@]}")
log "submitted array job $array_job and merge job $merge_job"

"$stwo" sweep "${sweep_args[@]}" --threads 1 --out "$tmp/local" 2>/dev/null

merged() { [ -f "$tmp/runs/all/summary.csv" ] && [ -z "$(squeue -h -j "$array_job,$merge_job" 2>/dev/null)" ]; }
wait_for "$wait_s" merged || { log "no merged result after ${wait_s} s: $(squeue 2>&1 | tr '\n' ' ')"; exit 1; }

# Task t of the 3 ran shard t+1/3, i.e. jobs t, t+3, ... of the 4, with --threads from --cpus-per-task.
for task in 0 1 2; do
  task_log="$tmp/runs/logs/sweep-${array_job}_$task.out"
  [ -f "$task_log" ] || { log "no log $task_log (%A_%a)"; exit 1; }
  grep -q "task $task .* $cpus CPUs" "$task_log" || { log "task $task's log lacks its CPU count: $(cat "$task_log")"; exit 1; }
  expected=$(for ((j = task; j < 4; j += 3)); do printf 'job-%06d.csv\n' $j; done)
  actual=$(ls "$tmp/runs/shard-$task/jobs")
  [ "$actual" = "$expected" ] || { log "task $task ran jobs [$actual], expected [$expected]"; exit 1; }
done
grep -q "merged 3 sweep directories" "$tmp/runs/logs/merge-$merge_job.out" || { log "merge log unexpected"; exit 1; }
if grep -q "warning" "$tmp/runs/logs/merge-$merge_job.out"; then log "merge warned: jobs missing"; exit 1; fi
"$python" "$root/tests/cluster/same_csv.py" "$tmp/runs/all/runs.csv" "$tmp/local/runs.csv"
"$python" "$root/tests/cluster/same_csv.py" "$tmp/runs/all/summary.csv" "$tmp/local/summary.csv"
log "PASS: the array sweep merged on Slurm equals the local sweep"
