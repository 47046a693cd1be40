#!/usr/bin/env bash
# Runs an experiment as a Slurm job array on a real single-node cluster started here (Debian's
# slurm-wlm and munge), merges it with a dependent job, and checks that the merged /runs equal a
# local `formsim sweep` of the same experiment (wall_time aside).
# Usage: slurm_test.sh FORMSIM. Exits 77 (skipped) when not root or Slurm/munge are missing.
set -euo pipefail
formsim=$(readlink -f "$1")
top=$(cd "$(dirname "$0")/../.." && pwd)
export PATH=$PATH:/usr/sbin:/sbin

skip() { echo "slurm_test: skipped: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root"
for b in slurmctld slurmd sbatch squeue sinfo munged munge; do
  command -v "$b" >/dev/null || skip "$b not installed"
done

work=$(mktemp -d /tmp/formsim-slurm.XXXXXX)
pids=()
munge_pid=""
cleanup() {
  status=$?
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  # Only a munged this script started is stopped.
  if [ -n "$munge_pid" ]; then kill "$munge_pid" 2>/dev/null || true; fi
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    echo "slurm_test: failed; logs:" >&2
    tail -n 30 "$work"/*.log "$work"/out/*.out 2>/dev/null >&2 || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT

# munge: reuse a running munged, else start one with a key (created if absent).
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  if [ ! -s /etc/munge/munge.key ]; then
    mkdir -p /etc/munge
    if command -v mungekey >/dev/null; then
      mungekey --create --keyfile=/etc/munge/munge.key
    elif command -v create-munge-key >/dev/null; then
      create-munge-key -f
    else
      dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 2>/dev/null
    fi
  fi
  chown munge:munge /etc/munge/munge.key
  chmod 0400 /etc/munge/munge.key
  mkdir -p /run/munge /var/lib/munge /var/log/munge
  chown munge:munge /run/munge /var/lib/munge /var/log/munge
  if command -v runuser >/dev/null; then
    runuser -u munge -- munged
  else
    sudo -u munge munged
  fi
  for _ in $(seq 50); do
    munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break
    sleep 0.2
  done
  munge -n | unmunge >/dev/null || { echo "slurm_test: munged did not start" >&2; exit 1; }
  munge_pid=$(cat /run/munge/munged.pid 2>/dev/null || true)
fi

# A one-node cluster on this machine; ports away from the defaults so a real Slurm is untouched.
host=$(hostname -s)
cpus=$(nproc)
mem=$(free -m | awk '/^Mem:/ {print int($2 * 0.9)}')
mkdir -p "$work/state" "$work/spool" "$work/out"
cat > "$work/slurm.conf" <<CONF
ClusterName=formsimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=formsim Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -D -c -f "$SLURM_CONF" > "$work/slurmctld.stdout.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$work/slurmd.stdout.log" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 120); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null | head -n1 || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || { echo "slurm_test: node not idle (state '$state')" >&2; exit 1; }

# The thesis's head-margin sweep when its scenario exists, else the smoke experiment.
experiment=$top/experiments/smoke.yaml
if [ -f "$top/scenarios/eight_offset.yaml" ]; then experiment=$top/experiments/headmargin.yaml; fi
ids=$(FORMSIM=$formsim "$top/scripts/slurm/submit.sh" "$experiment" "$work/out" 3 -- -q)
echo "slurm_test: $ids for $experiment"
array=${ids#array=}
array=${array%% *}
merge=${ids##*merge=}
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] || { echo "slurm_test: jobs still queued" >&2; exit 1; }
[ -f "$work/out/all.h5" ] || { echo "slurm_test: no merged file" >&2; exit 1; }

"$formsim" sweep "$experiment" -o "$work/local.h5" -q
"$formsim" export "$work/out/all.h5" --csv --omit wall_time -o "$work/slurm.csv"
"$formsim" export "$work/local.h5" --csv --omit wall_time -o "$work/local.csv"
cmp "$work/slurm.csv" "$work/local.csv"
echo "slurm_test: merged array output equals the local sweep ($(($(wc -l < "$work/local.csv") - 1)) runs)"
