#!/usr/bin/env bash
# A real Slurm cluster on this machine: starts munged, slurmctld and slurmd (Debian's
# slurm-wlm) with a generated one-node slurm.conf, then
#   1. submits the golden grid as a 4-task array plus the merge job (scripts/slurm/submit.sh)
#      and checks the merged table against results/golden/ with rlx diff;
#   2. submits a longer sweep, sends the running array SIGTERM (as Slurm does at a time limit),
#      lets the tasks requeue themselves and resume, and checks that the merged results are
#      byte-identical to the same sweep run locally without interruption.
# Stops every daemon it started, whatever happens. Needs root (the daemons run as root) and
# a built build/rlx. Usage: tests/slurm/run.sh   (about a minute; exit 0 when both pass)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
rlx="$root/build/rlx"
[ -x "$rlx" ] || { echo "slurm test: build rlx first (scripts/build.sh)" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "slurm test: needs root to run the Slurm daemons" >&2; exit 2; }
for c in munged slurmctld slurmd sbatch; do
  command -v "$c" >/dev/null || { echo "slurm test: $c missing (RLX_WITH_SLURM=1 scripts/install-deps.sh)" >&2; exit 2; }
done

work=$(mktemp -d /tmp/rlx-slurm-XXXXXX)
host=$(hostname -s)
export SLURM_CONF="$work/slurm.conf"
cleanup() {
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 1
  [ "${KEEP:-0}" = 1 ] || rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$work"/{state,spool,munge}

# munge: the packaged key, our own socket and pid file, so a system munged is not disturbed.
munged --socket="$work/munge/munge.socket" --pid-file="$work/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munge/seed" --force
cat >"$SLURM_CONF" <<CONF
ClusterName=rlxtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
JobRequeue=1
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SlurmctldPort=${RLX_SLURMCTLD_PORT:-16817}
SlurmdPort=${RLX_SLURMD_PORT:-16818}
MinJobAge=600
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=rlx Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -i
slurmd
for _ in $(seq 1 60); do
  sinfo -h -o %T 2>/dev/null | grep -qE "idle|mixed|allocated" && break
  sleep 0.5
done
sinfo -h -o "%P %D %T %c" | sed 's/^/slurm test: partition /'

# Waits (bounded) until job $1 has left the queue; fails when it did not complete.
wait_job() {
  local id=$1 limit=$2 state=""
  for _ in $(seq 1 "$limit"); do
    state=$(scontrol show job "$id" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1)
    case $state in COMPLETED) return 0 ;; FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY) break ;; esac
    sleep 1
  done
  echo "slurm test: job $id ended as '${state:-unknown}'" >&2
  scontrol show job "$id" >&2 || true
  return 1
}
submit() {  # GRID OUT TASKS [sbatch options] -> prints "ARRAY MERGE"
  local line
  line=$(RLX="$rlx" "$root/scripts/slurm/submit.sh" "$@")
  echo "slurm test: $line" >&2
  sed -n 's/array job \([0-9]*\) .*merge job \([0-9]*\).*/\1 \2/p' <<<"$line"
}

echo "slurm test 1: the golden grid as a 4-task array, then the merge"
read -r array merge < <(submit "$root/scenarios/ci/golden_grid.yaml" "$work/golden" 4 --cpus-per-task=1)
wait_job "$merge" 180
"$rlx" diff "$root/results/golden/golden_grid_table.csv" "$work/golden/merged/table.csv" \
  --key learner.learning_rate

echo "slurm test 2: SIGTERM to the running array, requeue, resume"
long="--set train.steps=400000"
"$rlx" sweep "$root/scenarios/ci/golden_grid.yaml" $long --jobs 2 --out "$work/reference" --quiet
read -r array merge < <(RLX_ARGS="$long" submit "$root/scenarios/ci/golden_grid.yaml" \
  "$work/stopped" 2 --cpus-per-task=1)
for _ in $(seq 1 600); do  # until both tasks run and one trial has finished
  [ "$(squeue -h -j "$array" -t RUNNING | wc -l)" -ge 2 ] &&
    ls "$work"/stopped/shard-*/trials/*/seed*/result.json >/dev/null 2>&1 && break
  sleep 0.1
done
scancel --batch --signal=TERM "$array"
wait_job "$merge" 300
grep -h "requeueing" "$work"/stopped/slurm-*.out || { echo "slurm test: no task was requeued" >&2; exit 1; }
cmp "$work/reference/results.csv" "$work/stopped/merged/results.csv"
cmp "$work/reference/table.csv" "$work/stopped/merged/table.csv"
echo "slurm test: both cases passed (golden table equal; SIGTERM + requeue byte-identical)"
