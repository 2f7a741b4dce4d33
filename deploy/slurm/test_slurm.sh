#!/usr/bin/env bash
# A real test of deploy/slurm/evosig.sbatch on a throw-away single-node Slurm 22.05 (Debian 12).
#
#   deploy/slurm/test_slurm.sh [BUILD_DIR]     (default: build; needs master/evosig-master, worker/evosig-worker)
#
# Runs as root, without systemd, and installs nothing (deploy/install-deps.sh installs slurm-wlm and
# munge). It starts a private munged (own key and socket), slurmctld and slurmd (own config, ports,
# state and logs, all under a temp dir; node name = `hostname -s`, address 127.0.0.1), then:
#   0. a local reference run: evosig-master run --preset smoke --local-workers 2 --no-report;
#   1. the smoke experiment through `sbatch evosig.sbatch` with 2 worker steps: results/ must equal
#      the reference byte for byte;
#   2. the same, but once evolution has written rows, `scancel --signal=USR1 --batch` (what Slurm's
#      --signal=B:USR1@120 does before the time limit): the batch shell forwards it to the master,
#      the master checkpoints and exits 0, the script requeues the job, the job restarts and resumes;
#      results/ must again equal the reference, and the job must show Restarts>=1;
#   3. a hard `scontrol requeue` in the middle of a run (Slurm SIGTERMs every step, the master
#      checkpoints on SIGTERM): the restarted job resumes and results/ must equal the reference;
#   4. a master job without workers plus a one-task evosig-workers.sbatch array reading
#      master.endpoint; USR1-requeue of the master: the worker follows the master's new endpoint,
#      both jobs complete, results/ must equal the reference;
#   5. SECURITY=curve (on loopback): the script makes and authorizes a worker key, the master runs
#      with --curve and the workers with its public key; results/ must equal the reference.
# Prints PASS/FAIL lines, exits non-zero on any failure, and stops every daemon and job it started.
# EVOSIG_SLURM_TEST_KEEP=1 keeps the temp dir (logs) for inspection.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=$(realpath -m "${1:-$repo/build}")
master_bin=$build/master/evosig-master
worker_bin=$build/worker/evosig-worker
NAME=test_slurm
source "$repo/tests/support/shell_test.sh"

require_root "starts slurmctld, slurmd and munged"
require_tools munged mungekey munge unmunge slurmctld slurmd sbatch sinfo scontrol scancel squeue
[ -x "$master_bin" ] && [ -x "$worker_bin" ] || fatal "no binaries in $build (build evosig-master and evosig-worker)"

tmp=$(mktemp -d /tmp/evosig-slurm-test.XXXXXX)
chmod 700 "$tmp"
host=$(hostname -s)
export SLURM_CONF=$tmp/slurm.conf
jobs_submitted=()
pids=()

cleanup() {
  local rc=$?
  set +e
  if [ -f "$SLURM_CONF" ] && [ ${#jobs_submitted[@]} -gt 0 ]; then
    scancel "${jobs_submitted[@]}" 2> /dev/null
    sleep 2
  fi
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill -TERM "$(cat "$pidfile")" 2> /dev/null
  done
  for p in "${pids[@]}"; do kill -TERM "$p" 2> /dev/null; done
  for _ in $(seq 1 20); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2> /dev/null && alive=1; done
    for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
      [ -s "$pidfile" ] && kill -0 "$(cat "$pidfile")" 2> /dev/null && alive=1
    done
    [ "$alive" = 0 ] && break
    sleep 0.5
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2> /dev/null; done
  # Job processes left behind by a killed slurmd (slurmstepd and its children) belong to our jobs only.
  for pidfile in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill -KILL "$(cat "$pidfile")" 2> /dev/null
  done
  if [ "${EVOSIG_SLURM_TEST_KEEP:-0}" = 1 ] || [ "$rc" -ne 0 ]; then
    echo "test_slurm: logs kept in $tmp"
  else
    rm -rf "$tmp"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

free_port() {  # a TCP port nobody listens on, from a range away from the usual services
  local p
  for _ in $(seq 1 50); do
    p=$((20000 + RANDOM % 20000))
    ss -Htln "sport = :$p" 2> /dev/null | grep -q . || ss -Htln "sport = :$((p + 1))" 2> /dev/null | grep -q . \
      || { echo "$p"; return 0; }
  done
  return 1
}

# ---- 0. reference run ------------------------------------------------------------------------------
say "reference: local smoke run with 2 workers"
"$master_bin" run --preset smoke --local-workers 2 --out "$tmp/local" --no-report > "$tmp/local.log" 2>&1 \
  || fatal "the local reference run failed (see $tmp/local.log)"
[ -s "$tmp/local/results/evolution.csv" ] || fatal "the reference run wrote no results/evolution.csv"
say "reference done"

# ---- start munge and Slurm -------------------------------------------------------------------------
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key" > /dev/null 2>&1 \
  || dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" \
  > "$tmp/munge/munged.out" 2>&1 || fatal "munged did not start: $(cat "$tmp/munge/munged.out" "$tmp/munge/munged.log" 2> /dev/null)"
for _ in $(seq 1 120); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.25; done  # a bound, for loaded machines
munge -S "$tmp/munge/munge.socket" -n | unmunge -S "$tmp/munge/munge.socket" > /dev/null 2>&1 \
  || fatal "munge credential round trip failed"

ctld_port=$(free_port) || fatal "no free port"
sed -e "s|@HOST@|$host|g" -e "s|@DIR@|$tmp|g" -e "s|@CTLD_PORT@|$ctld_port|g" -e "s|@SLURMD_PORT@|$((ctld_port + 1))|g" \
  "$here/slurm.conf" > "$SLURM_CONF"
slurmctld -D -c -f "$SLURM_CONF" > "$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 1 360); do  # up to 3 minutes: a bound, not a wait
  state=$(sinfo -h -n "$host" -o %t 2> /dev/null | head -n1)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fatal "node $host not idle after 180 s (state '$state'); see $tmp/log"
pass "single-node Slurm up: node $host idle (controller port $ctld_port)"

job_field() { scontrol show job "$1" 2> /dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n1; }

wait_job_done() {  # wait_job_done JOBID TIMEOUT: until COMPLETED/FAILED/...; prints the final state
  local id=$1 limit=$2 st="" waited=0
  while [ "$waited" -lt "$limit" ]; do
    st=$(job_field "$id" JobState)
    case "$st" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE) break ;; esac
    # A requeued job waits cred_expire (10 s here) for its BeginTime. Do not force StartTime=now: a
    # job started before its old credential expired is killed ("Job credential revoked").
    sleep 1
    waited=$((waited + 1))
  done
  echo "$st"
}

submit() {  # submit NAME: submits the smoke run into $tmp/NAME, prints the job id
  sbatch --parsable --ntasks=2 --output="$tmp/$1.slurm.out" \
    "--export=ALL,RUN_DIR=$tmp/$1,PRESET=smoke,WORKERS=2,EVOSIG_BIN_DIR=$build,REPORT=0" \
    "$here/evosig.sbatch"
}

compare() {  # compare NAME: results/ (without the per-run parts) equal to the reference
  if [ ! -s "$tmp/$1/results/evolution.csv" ]; then
    fail "$1: no results (see $tmp/$1.slurm.out and $tmp/$1/log)"
    return 1
  fi
  if diff -r -x parts "$tmp/local/results" "$tmp/$1/results" > "$tmp/$1.diff" 2>&1; then
    pass "$1: results/ byte-identical to the local run ($(find "$tmp/$1/results" -path '*/parts' -prune -o -type f -print | wc -l) files)"
  else
    fail "$1: results/ differ from the local run: $(head -c 600 "$tmp/$1.diff")"
  fi
}

wait_evolution_rows() {  # wait_evolution_rows NAME JOBID: until an evolution part has >= 2 rows
  local waited=0
  while [ "$waited" -lt 600 ]; do
    for f in "$tmp/$1"/results/parts/evolution_*.csv; do
      [ -f "$f" ] && [ "$(wc -l < "$f")" -ge 2 ] && return 0
    done
    [ "$(job_field "$2" JobState)" = COMPLETED ] && return 1
    sleep 0.2
    waited=$((waited + 1))
  done
  return 1
}

# ---- 1. one allocation, master + 2 worker steps ------------------------------------------------------
say "1: sbatch evosig.sbatch (smoke, 2 workers)"
job=$(submit plain) || fatal "sbatch failed"
jobs_submitted+=("$job")
st=$(wait_job_done "$job" 240)
if [ "$st" = COMPLETED ] && [ "$(job_field "$job" ExitCode)" = 0:0 ]; then
  pass "plain: job $job COMPLETED, exit 0:0 ($(( $(date +%s) - t_start ))s so far)"
else
  fail "plain: job $job ended $st exit $(job_field "$job" ExitCode); output: $(tail -n 20 "$tmp/plain.slurm.out")"
fi
compare plain

# ---- 2. time-limit pattern: USR1 to the batch shell -> checkpoint -> scontrol requeue -> resume ------
say "2: USR1 to the batch shell in the middle of evolution"
job=$(submit usr1) || fatal "sbatch failed"
jobs_submitted+=("$job")
if wait_evolution_rows usr1 "$job"; then
  scancel --signal=USR1 --batch "$job"
  say "2: sent USR1 to job $job"
  st=$(wait_job_done "$job" 300)
  restarts=$(job_field "$job" Restarts)
  if [ "$st" = COMPLETED ] && [ "${restarts:-0}" -ge 1 ] && grep -q "requeueing job" "$tmp/usr1.slurm.out" \
    && grep -q ": resume " "$tmp/usr1.slurm.out"; then
    pass "usr1: job $job checkpointed, requeued itself, resumed and COMPLETED (Restarts=$restarts)"
  else
    fail "usr1: job $job state $st Restarts=${restarts:-?}; output: $(tail -n 30 "$tmp/usr1.slurm.out")"
  fi
  compare usr1
else
  fail "usr1: evolution never wrote rows (job $job $(job_field "$job" JobState))"
fi

# ---- 3. forced requeue: Slurm kills the running job (SIGTERM to every step) and starts it again -------
say "3: scontrol requeue in the middle of evolution"
job=$(submit requeue) || fatal "sbatch failed"
jobs_submitted+=("$job")
if wait_evolution_rows requeue "$job"; then
  scontrol requeue "$job"
  say "3: requeued job $job"
  st=$(wait_job_done "$job" 300)
  restarts=$(job_field "$job" Restarts)
  if [ "$st" = COMPLETED ] && [ "${restarts:-0}" -ge 1 ] && grep -q ": resume " "$tmp/requeue.slurm.out"; then
    pass "requeue: job $job requeued, resumed and COMPLETED (Restarts=$restarts)"
  else
    fail "requeue: job $job state $st Restarts=${restarts:-?}; output: $(tail -n 30 "$tmp/requeue.slurm.out")"
  fi
  compare requeue
else
  fail "requeue: evolution never wrote rows (job $job $(job_field "$job" JobState))"
fi

# ---- 4. master job without workers + a worker array that connects back through master.endpoint ------
say "4: master job (WORKERS=0) + evosig-workers.sbatch array, USR1 requeue of the master in the middle"
mjob=$(sbatch --parsable --ntasks=1 --output="$tmp/array.slurm.out" \
  "--export=ALL,RUN_DIR=$tmp/array,PRESET=smoke,WORKERS=0,EVOSIG_BIN_DIR=$build,REPORT=0" \
  "$here/evosig.sbatch") || fatal "sbatch failed"
jobs_submitted+=("$mjob")
# One array task: with 2 CPUs, a second one could take the CPU the requeued master needs.
wjob=$(sbatch --parsable --array=0-0 --output="$tmp/array-workers-%a.slurm.out" \
  "--export=ALL,RUN_DIR=$tmp/array,EVOSIG_BIN_DIR=$build,WAIT_SECONDS=120,MAX_SILENCE=60" \
  "$here/evosig-workers.sbatch") || fatal "sbatch failed"
jobs_submitted+=("$wjob")
if wait_evolution_rows array "$mjob"; then
  scancel --signal=USR1 --batch "$mjob"
  say "4: sent USR1 to master job $mjob"
  st=$(wait_job_done "$mjob" 300)
  wst=$(wait_job_done "$wjob" 120)
  restarts=$(job_field "$mjob" Restarts)
  if [ "$st" = COMPLETED ] && [ "${restarts:-0}" -ge 1 ] && [ "$wst" = COMPLETED ] \
    && grep -q "reconnecting" "$tmp/array-workers-0.slurm.out"; then
    pass "array: master job $mjob requeued and resumed (Restarts=$restarts); worker array $wjob followed the new endpoint and COMPLETED"
  else
    fail "array: master $mjob $st Restarts=${restarts:-?}, workers $wjob $wst; workers: $(tail -n 10 "$tmp/array-workers-0.slurm.out" 2> /dev/null)"
  fi
  compare array
else
  fail "array: evolution never wrote rows (job $mjob $(job_field "$mjob" JobState))"
fi

# ---- 5. CURVE through evosig.sbatch (keygen, authorized/, worker keys), on loopback ---------------------
say "5: SECURITY=curve (BIND on loopback)"
job=$(sbatch --parsable --ntasks=2 --output="$tmp/curve.slurm.out" \
  "--export=ALL,RUN_DIR=$tmp/curve,PRESET=smoke,WORKERS=2,EVOSIG_BIN_DIR=$build,REPORT=0,SECURITY=curve,BIND=tcp://127.0.0.1:0" \
  "$here/evosig.sbatch") || fatal "sbatch failed"
jobs_submitted+=("$job")
st=$(wait_job_done "$job" 240)
if [ "$st" = COMPLETED ] && [ -s "$tmp/curve/keys/master.pub" ] && [ -s "$tmp/curve/keys/authorized/slurm-worker.pub" ] \
  && grep -q "security curve" "$tmp/curve.slurm.out" && grep -q -- "--curve" "$tmp/curve.slurm.out"; then
  pass "curve: job $job COMPLETED with CURVE keys in $tmp/curve/keys"
else
  fail "curve: job $job ended $st; output: $(tail -n 20 "$tmp/curve.slurm.out")"
fi
compare curve

say "done in $(( $(date +%s) - t_start ))s with $failures failure(s)"
[ "$failures" -eq 0 ] && echo "PASS: test_slurm" || echo "FAIL: test_slurm ($failures failures)"
[ "$failures" -eq 0 ]
