#!/bin/bash
# evosig in one Slurm allocation: the master and WORKERS workers run as separate job steps.
#
#   sbatch --ntasks=8 --time=24:00:00 --output=runs/exp1-slurm-%j.out \
#          --export=ALL,RUN_DIR=$PWD/runs/exp1,PRESET=paper,EVOSIG_BIN_DIR=$PWD/build \
#          deploy/slurm/evosig.sbatch
#
# Parameters (environment, e.g. through --export=ALL,NAME=VALUE,...):
#   RUN_DIR         run directory on a file system all nodes share (required)
#   PRESET | CONFIG smoke|demo|paper, or an ExperimentConfig textproto (needed for a new run only)
#   WORKERS         worker processes (default: $SLURM_NTASKS, one per task; the master shares a task)
#   EVOSIG_BIN_DIR  a build tree (master/evosig-master, worker/evosig-worker) or a bin dir holding
#                   both; default: both found on PATH
#   SECURITY        auto (default): loopback without keys when the job has one node, CURVE otherwise;
#                   curve; insecure (plain TCP on every interface, trusted networks only)
#   BIND            the master's --bind (default tcp://127.0.0.1:0 on one node, tcp://*:0 otherwise:
#                   an ephemeral port, published in RUN_DIR/master.endpoint)
#   WORKER_CAPACITY tasks a worker holds at once (default 2)
#   REPORT=0        no report at the end (--no-report); PYTHON: the report's interpreter (--python)
#   REQUEUE=0       do not requeue itself after the time-limit signal
#   MASTER_ARGS / WORKER_ARGS  extra arguments, split on spaces
#
# Life cycle. Every (re)start of this script looks at RUN_DIR: if RUN_DIR/config.textproto exists the
# master resumes the run from its newest valid checkpoint, otherwise it starts one. 120 s before the
# time limit Slurm sends SIGUSR1 to this batch shell only (--signal=B:...); the trap forwards it to the
# master step, the master writes a checkpoint and exits 0, and then this script calls
# `scontrol requeue $SLURM_JOB_ID`: the job goes back to PENDING and later runs this script again from
# the top (SLURM_RESTART_COUNT counts the restarts, --open-mode=append keeps one log). SIGTERM
# (scancel, preemption, the time limit itself) is forwarded the same way but does not requeue (Slurm
# requeues preempted jobs itself when PreemptMode=REQUEUE). A manual "checkpoint and requeue" is
# `scancel --signal=USR1 --batch JOBID`.
#
# Steps. The master runs as `srun -n1 -N1 --overlap`: an overlapping step takes no CPUs away from the
# other steps (Slurm >= 21.08: it shares all resources with all steps), so all tasks of the
# allocation stay available for workers and the master's light NSGA-II loop shares a core with one.
# Each worker is its own `srun -n1 -N1 --exact` step (--exact: only the CPUs it asks for; without it a
# step takes every CPU of its node and the next worker step blocks). Steps are independent: a worker
# that crashes ends only its own step (no --kill-on-bad-exit in play), its slot restarts it, and the
# master re-dispatches its tasks. A worker refused by the master (exit 3: wrong build, bad key) is not
# restarted.
#SBATCH --job-name=evosig
#SBATCH --ntasks=2
#SBATCH --cpus-per-task=1
#SBATCH --signal=B:USR1@120
#SBATCH --requeue
#SBATCH --open-mode=append
set -uo pipefail

log() { echo "[evosig.sbatch $(date '+%F %T')] $*"; }
die() { log "error: $*"; exit 2; }

[ -n "${RUN_DIR:-}" ] || die "set RUN_DIR (sbatch --export=ALL,RUN_DIR=...)"
RUN_DIR=$(realpath -m "$RUN_DIR")
WORKERS=${WORKERS:-${SLURM_NTASKS:-1}}
WORKER_CAPACITY=${WORKER_CAPACITY:-2}
SECURITY=${SECURITY:-auto}
REPORT=${REPORT:-1}
REQUEUE=${REQUEUE:-1}
MAX_WORKER_RESTARTS=${MAX_WORKER_RESTARTS:-20}

find_bin() {  # find_bin NAME SUBDIR
  local name=$1 sub=$2
  if [ -n "${EVOSIG_BIN_DIR:-}" ]; then
    for c in "$EVOSIG_BIN_DIR/$name" "$EVOSIG_BIN_DIR/$sub/$name"; do
      [ -x "$c" ] && { echo "$c"; return 0; }
    done
    return 1
  fi
  command -v "$name"
}
MASTER_BIN=$(find_bin evosig-master master) || die "evosig-master not found (EVOSIG_BIN_DIR=${EVOSIG_BIN_DIR:-})"
WORKER_BIN=$(find_bin evosig-worker worker) || die "evosig-worker not found (EVOSIG_BIN_DIR=${EVOSIG_BIN_DIR:-})"

nodes=${SLURM_JOB_NUM_NODES:-1}
if [ "$SECURITY" = auto ]; then
  if [ "$nodes" -le 1 ]; then SECURITY=loopback; else SECURITY=curve; fi
fi
case "$SECURITY" in
  loopback) BIND=${BIND:-tcp://127.0.0.1:0} ;;
  curve | insecure) BIND=${BIND:-tcp://*:0} ;;
  *) die "SECURITY must be auto, loopback, curve or insecure (got $SECURITY)" ;;
esac

mkdir -p "$RUN_DIR/log" || die "cannot create $RUN_DIR"
master_args=()
worker_security=()
if [ "$SECURITY" = curve ]; then
  # One key pair for the workers of this job, authorized before the master starts. The master makes
  # its own pair (keys/master.key, keys/master.pub) on its first start.
  mkdir -p "$RUN_DIR/keys/authorized" && chmod 700 "$RUN_DIR/keys"
  wkey="$RUN_DIR/keys/slurm-worker"
  if [ ! -f "$wkey.key" ]; then
    "$WORKER_BIN" keygen --out "$wkey" || die "evosig-worker keygen failed"
  fi
  cp "$wkey.pub" "$RUN_DIR/keys/authorized/slurm-worker.pub"
  master_args+=(--curve)
  worker_security=(--master-key "$RUN_DIR/keys/master.pub" --key "$wkey.key")
elif [ "$SECURITY" = insecure ]; then
  master_args+=(--insecure)
fi

if [ -f "$RUN_DIR/config.textproto" ]; then
  mode=resume
  master_cmd=("$MASTER_BIN" resume "$RUN_DIR")
else
  mode=run
  master_cmd=("$MASTER_BIN" run --out "$RUN_DIR")
  if [ -n "${CONFIG:-}" ]; then master_cmd+=(--config "$(realpath "$CONFIG")")
  elif [ -n "${PRESET:-}" ]; then master_cmd+=(--preset "$PRESET")
  else die "a new run needs PRESET or CONFIG"; fi
fi
[ "$REPORT" = 0 ] && master_cmd+=(--no-report)
[ -n "${PYTHON:-}" ] && master_cmd+=(--python "$PYTHON")
# shellcheck disable=SC2206  # MASTER_ARGS/WORKER_ARGS are split on purpose
master_cmd+=(--bind "$BIND" --local-workers 0 "${master_args[@]}" ${MASTER_ARGS:-})

log "job ${SLURM_JOB_ID:-?} restart ${SLURM_RESTART_COUNT:-0} on ${SLURMD_NODENAME:-?} ($nodes nodes): $mode $RUN_DIR," \
  "$WORKERS workers, security $SECURITY"
# The endpoint of a previous start is stale; workers (here and in worker arrays) wait for the new one.
rm -f "$RUN_DIR/master.endpoint"

got_signal=""
master_pid=""
forward() {
  got_signal=$1
  log "received SIG$1; forwarding it to the master step"
  [ -n "$master_pid" ] && kill -s "$1" "$master_pid" 2>/dev/null
}
trap 'forward USR1' USR1
trap 'forward TERM' TERM
trap 'forward INT' INT

log "master: ${master_cmd[*]}"
srun --overlap -n1 -N1 ${SLURMD_NODENAME:+-w "$SLURMD_NODENAME"} --job-name=evosig-master "${master_cmd[@]}" &
master_pid=$!

# Wait for the rendezvous file (a signal may interrupt sleep; the loop just goes on).
endpoint=""
for _ in $(seq 1 600); do
  if [ -s "$RUN_DIR/master.endpoint" ]; then endpoint=$(head -n1 "$RUN_DIR/master.endpoint"); break; fi
  kill -0 "$master_pid" 2>/dev/null || break
  sleep 0.5
done

slot() {  # slot INDEX: keeps one worker step running while the master runs
  local i=$1 restarts=0 rc pid
  trap '[ -n "${pid:-}" ] && kill -TERM "$pid" 2>/dev/null; exit 0' TERM
  trap '' USR1 INT
  while kill -0 "$master_pid" 2>/dev/null; do
    # shellcheck disable=SC2086
    srun --exact -n1 -N1 --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}" --job-name="evosig-worker-$i" \
      --output="$RUN_DIR/log/slurm-${SLURM_JOB_ID:-0}-worker-$i.log" --open-mode=append \
      "$WORKER_BIN" --connect "$endpoint" --capacity "$WORKER_CAPACITY" "${worker_security[@]}" ${WORKER_ARGS:-} &
    pid=$!
    wait "$pid"
    rc=$?
    pid=""
    case $rc in
      0) return 0 ;;  # the master shut the worker down (finished, or stopped for a checkpoint)
      3) log "worker $i refused by the master (exit 3); not restarting it"; return 3 ;;
    esac
    restarts=$((restarts + 1))
    if [ "$restarts" -gt "$MAX_WORKER_RESTARTS" ]; then log "worker $i failed $restarts times; giving up on it"; return "$rc"; fi
    log "worker $i exited with $rc; restarting it (restart $restarts)"
    sleep 5
  done
}

slot_pids=()
if [ -n "$endpoint" ]; then
  log "master endpoint $endpoint; starting $WORKERS worker steps"
  for i in $(seq 0 $((WORKERS - 1))); do
    slot "$i" &
    slot_pids+=($!)
  done
else
  log "the master did not publish an endpoint (see $RUN_DIR/log/master.log)"
fi

# `wait` returns early when a trapped signal arrives; keep waiting until the master step has ended.
while true; do
  wait "$master_pid"
  rc=$?
  kill -0 "$master_pid" 2>/dev/null || break
done
log "master step ended with exit code $rc"

# Workers exit 0 on the master's shutdown message at the end of a run; after a checkpoint stop they
# wait for the master to come back (a pause), so stop the worker steps that are still running.
for _ in $(seq 1 5); do
  alive=0
  for p in "${slot_pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
  [ "$alive" = 0 ] && break
  sleep 1
done
for p in "${slot_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
wait "${slot_pids[@]}" 2>/dev/null

finished() { compgen -G "$RUN_DIR/results/*.csv" > /dev/null; }
if [ "$got_signal" = USR1 ] && [ "$rc" = 0 ] && [ "$REQUEUE" != 0 ] && ! finished && [ -n "${SLURM_JOB_ID:-}" ]; then
  log "checkpoint written; requeueing job $SLURM_JOB_ID (it resumes when it starts again)"
  # The controller marks the job for requeue before scontrol returns and then kills this script;
  # whatever this script exits with, the job goes back to PENDING.
  if scontrol requeue "$SLURM_JOB_ID"; then exit 0; fi
  log "scontrol requeue failed; the checkpoint is in $RUN_DIR, resubmit to continue"
  exit 1
fi
exit "$rc"
