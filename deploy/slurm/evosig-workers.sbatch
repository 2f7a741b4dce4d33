#!/bin/bash
# evosig workers as a Slurm job array that connects back to a running master.
#
#   # the master (no workers of its own), then 16 single-core workers wherever the cluster has room:
#   sbatch --ntasks=1 --export=ALL,RUN_DIR=$PWD/runs/exp1,PRESET=paper,WORKERS=0,SECURITY=curve,... deploy/slurm/evosig.sbatch
#   sbatch --array=0-15 --export=ALL,RUN_DIR=$PWD/runs/exp1,EVOSIG_BIN_DIR=$PWD/build,WORKER_KEY=... \
#          deploy/slurm/evosig-workers.sbatch
#
# Each array task waits for RUN_DIR/master.endpoint (the master's rendezvous file) and runs one worker
# step against it. A master that stops for a checkpoint is a pause to the worker: it reconnects with
# back-off. If the master comes back on another address (evosig.sbatch binds port 0 by default and
# rewrites the file on every start), the task restarts its worker on the new endpoint. The worker exits
# 0 when the run is finished (or after MAX_SILENCE without a master); the task then ends if the run has
# results, else waits up to WAIT_SECONDS for a new endpoint. So the array outlives the master's
# requeues. RUN_DIR must be on a file system that both jobs see.
#
# Parameters (environment):
#   RUN_DIR          run directory of the master (required)
#   EVOSIG_BIN_DIR   a build tree or a bin dir holding evosig-worker (default: PATH)
#   WAIT_SECONDS     how long to wait for a (new) endpoint before giving up (default 900)
#   WORKER_CAPACITY  tasks held at once (default 2)
#   MAX_SILENCE      the worker's --max-silence (default 300 s)
#   WORKER_KEY       CURVE: the worker's secret key file (PREFIX.key from `evosig-worker keygen`, its
#                    .pub copied into RUN_DIR/keys/authorized/ before the master starts); with it the
#                    worker also gets --master-key ${MASTER_PUB:-RUN_DIR/keys/master.pub}
#   WORKER_ARGS      extra worker arguments, split on spaces
#SBATCH --job-name=evosig-workers
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --open-mode=append
set -uo pipefail

log() { echo "[evosig-workers.sbatch ${SLURM_ARRAY_JOB_ID:-${SLURM_JOB_ID:-?}}_${SLURM_ARRAY_TASK_ID:-0} $(date '+%F %T')] $*"; }
die() { log "error: $*"; exit 2; }

[ -n "${RUN_DIR:-}" ] || die "set RUN_DIR"
RUN_DIR=$(realpath -m "$RUN_DIR")
WAIT_SECONDS=${WAIT_SECONDS:-900}
WORKER_CAPACITY=${WORKER_CAPACITY:-2}
MAX_SILENCE=${MAX_SILENCE:-300}
if [ -n "${EVOSIG_BIN_DIR:-}" ]; then
  WORKER_BIN=""
  for c in "$EVOSIG_BIN_DIR/evosig-worker" "$EVOSIG_BIN_DIR/worker/evosig-worker"; do [ -x "$c" ] && WORKER_BIN=$c && break; done
else
  WORKER_BIN=$(command -v evosig-worker || true)
fi
[ -n "$WORKER_BIN" ] || die "evosig-worker not found (EVOSIG_BIN_DIR=${EVOSIG_BIN_DIR:-})"
security=()
if [ -n "${WORKER_KEY:-}" ]; then
  security=(--master-key "${MASTER_PUB:-$RUN_DIR/keys/master.pub}" --key "$WORKER_KEY")
fi

finished() { compgen -G "$RUN_DIR/results/*.csv" > /dev/null; }
mtime() { stat -c %Y "$1" 2>/dev/null || echo 0; }

pid=""
trap '[ -n "$pid" ] && kill -TERM "$pid" 2>/dev/null; log "terminated"; exit 0' TERM INT
last_mtime=0
while true; do
  if finished; then log "the run has its results; done"; exit 0; fi
  # Wait for an endpoint written after the one we last used.
  waited=0
  until [ -s "$RUN_DIR/master.endpoint" ] && [ "$(mtime "$RUN_DIR/master.endpoint")" -gt "$last_mtime" ]; do
    if [ "$waited" -ge "$WAIT_SECONDS" ]; then log "no (new) master endpoint in ${WAIT_SECONDS}s; done"; exit 0; fi
    finished && { log "the run has its results; done"; exit 0; }
    sleep 2
    waited=$((waited + 2))
  done
  last_mtime=$(mtime "$RUN_DIR/master.endpoint")
  endpoint=$(head -n1 "$RUN_DIR/master.endpoint")
  if [ ${#security[@]} -gt 0 ]; then
    for _ in $(seq 1 30); do [ -s "${MASTER_PUB:-$RUN_DIR/keys/master.pub}" ] && break; sleep 1; done
  fi
  log "connecting to $endpoint"
  # shellcheck disable=SC2086
  srun -n1 "$WORKER_BIN" --connect "$endpoint" --capacity "$WORKER_CAPACITY" --max-silence "$MAX_SILENCE" \
    "${security[@]}" ${WORKER_ARGS:-} &
  pid=$!
  # A restarted master on a fixed port is found again by the worker itself (a pause). One that came
  # back on another address rewrites the endpoint file: follow it.
  moved=0
  while kill -0 "$pid" 2> /dev/null; do
    sleep 2
    if [ -s "$RUN_DIR/master.endpoint" ] && [ "$(head -n1 "$RUN_DIR/master.endpoint")" != "$endpoint" ]; then
      log "the master moved to $(head -n1 "$RUN_DIR/master.endpoint"); reconnecting"
      moved=1
      kill -TERM "$pid" 2> /dev/null
      break
    fi
  done
  wait "$pid"
  rc=$?
  pid=""
  [ "$moved" = 1 ] && { last_mtime=0; continue; }
  case $rc in
    0) log "worker exited 0 (the run is finished, or the master was silent for ${MAX_SILENCE}s)" ;;
    3) log "worker refused by the master (exit 3: build or key mismatch); giving up"; exit 3 ;;
    *) log "worker failed with exit code $rc; retrying"; sleep 5; last_mtime=0 ;;
  esac
done
