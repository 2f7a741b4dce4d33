#!/usr/bin/env bash
# deploy/slurm/evosig.sbatch and evosig-workers.sbatch on a multi-node Slurm 22.05: slurmctld in one
# network namespace and a slurmd in each of three others (nodes evn1-evn3, each its own NodeName and
# NodeAddr on a private test network, tests/netns/testbed.sh).
#
#   deploy/slurm/test_slurm_multinode.sh [BUILD_DIR]
#
# As root, without systemd, installing nothing. Checks, against a local reference run of the smoke
# experiment: the master job (WORKERS=0, SECURITY=curve, bound to its node's address) on evn1 and a
# 2-task worker array on the other nodes (--exclusive: one node each), reaching the master across the network with CURVE;
# `scontrol requeue` of the master job once evolution has written rows; the requeued master resumes,
# the array's workers follow its new endpoint, both jobs complete and results/ is byte-identical to
# the reference. EVOSIG_SLURM_TEST_KEEP=1 keeps the temp dir.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=$(realpath -m "${1:-$repo/build}")
master_bin=$build/master/evosig-master
NAME=slurm-multinode
source "$repo/tests/support/shell_test.sh"

require_root "starts munge, Slurm daemons and network namespaces"
require_tools munged munge slurmctld slurmd sbatch sinfo scontrol scancel ip
[ -x "$master_bin" ] || fatal "no binaries in $build"

tmp=$(mktemp -d /tmp/evosig-slurm-mn.XXXXXX)
chmod 700 "$tmp"
export SLURM_CONF=$tmp/slurm.conf
source "$repo/tests/netns/testbed.sh"
tb_on_exit() {
  [ -s "$tmp/munge/munged.pid" ] && kill -TERM "$(cat "$tmp/munge/munged.pid")" 2> /dev/null
  if [ "${EVOSIG_SLURM_TEST_KEEP:-0}" = 1 ] || [ "$failures" -ne 0 ]; then echo "logs kept in $tmp"; else rm -rf "$tmp"; fi
}
trap 'tb_on_exit' EXIT

say "reference: local smoke run with 2 workers"
"$master_bin" run --preset smoke --local-workers 2 --out "$tmp/local" --no-report > "$tmp/local.log" 2>&1 \
  || fatal "the local reference run failed (see $tmp/local.log)"

# ---- munge (root namespace: a unix socket every namespace reaches) and the four hosts -----------------
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge"
mungekey --create --keyfile="$tmp/munge/munge.key" > /dev/null 2>&1 \
  || dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" \
  > "$tmp/munge/munged.out" 2>&1 || fatal "munged did not start"
for _ in $(seq 1 300); do [ -S "$tmp/munge/munge.socket" ] && break; sleep 0.1; done

tb_create 0:0:0 0:0:0 0:0:0 0:0:0 || fatal "testbed not created"
nodes=""
for i in 1 2 3; do
  nodes+="NodeName=evn$i NodeAddr=$(tb_addr "$i") CPUs=2 RealMemory=1000 State=UNKNOWN"$'\n'
  mkdir -p "$tmp/spool/evn$i"
done
# Ports only need to be free inside our namespaces, which nothing else uses.
sed -e "s|@HOST@|$(hostname -s)|g" -e "s|@DIR@|$tmp|g" -e "s|@CTLD_ADDR@|$(tb_addr 0)|g" \
  -e "s|@CTLD_PORT@|6817|g" -e "s|@SLURMD_PORT@|6818|g" "$here/slurm-multinode.conf" \
  | /usr/bin/python3 -c "import sys; sys.stdout.write(sys.stdin.read().replace('@NODES@', sys.argv[1].strip()))" "$nodes" \
    > "$SLURM_CONF"
tb_spawn 0 "$tmp/log/slurmctld.out" slurmctld -D -c -f "$SLURM_CONF"
for i in 1 2 3; do tb_spawn "$i" "$tmp/log/slurmd-evn$i.out" slurmd -D -N "evn$i" -f "$SLURM_CONF"; done
in_ctl() { tb_exec 0 "$@"; }
idle=0
for _ in $(seq 1 720); do
  idle=$(in_ctl sinfo -h -N -o '%N %t' 2> /dev/null | grep -c ' idle$')
  [ "$idle" -eq 3 ] && break
  sleep 0.25
done
[ "$idle" -eq 3 ] || fatal "not all 3 nodes idle after 180 s: $(in_ctl sinfo -N 2>&1); see $tmp/log"
pass "multi-node Slurm up: evn1-evn3 idle at $(tb_addr 1)-$(tb_addr 3), controller at $(tb_addr 0)"

job_field() { in_ctl scontrol show job "$1" 2> /dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n1; }
wait_state() {  # wait_state JOBID LIMIT STATE...: until the job is in one of STATEs; prints it
  local id=$1 limit=$2 st="" t0
  shift 2
  t0=$(date +%s)
  while [ $(($(date +%s) - t0)) -lt "$limit" ]; do
    st=$(job_field "$id" JobState)
    for want in "$@"; do [ "$st" = "$want" ] && { echo "$st"; return 0; }; done
    sleep 0.5
  done
  echo "$st"
  return 1
}
final_states=(COMPLETED FAILED CANCELLED TIMEOUT NODE_FAIL OUT_OF_MEMORY BOOT_FAIL DEADLINE)

run=$tmp/run
say "master job on evn1 (WORKERS=0, SECURITY=curve), worker array of 2 on evn2, evn3"
mjob=$(in_ctl sbatch --parsable --ntasks=1 --nodelist=evn1 --output="$tmp/master.slurm.out" \
  "--export=ALL,RUN_DIR=$run,PRESET=smoke,WORKERS=0,SECURITY=curve,EVOSIG_BIN_DIR=$build,REPORT=0" \
  "$here/evosig.sbatch") || fatal "sbatch (master) failed"
wjob=$(in_ctl sbatch --parsable --array=0-1 --exclude=evn1 --exclusive --ntasks=1 --output="$tmp/workers-%a.slurm.out" \
  "--export=ALL,RUN_DIR=$run,EVOSIG_BIN_DIR=$build,WORKER_KEY=$run/keys/slurm-worker.key,WAIT_SECONDS=120,MAX_SILENCE=60" \
  "$here/evosig-workers.sbatch") || fatal "sbatch (workers) failed"
tb_on_exit_jobs() { in_ctl scancel "$mjob" "$wjob" 2> /dev/null; }

rows() {
  local f
  for f in "$run"/results/parts/evolution_*.csv; do [ -f "$f" ] && [ "$(wc -l < "$f")" -ge 2 ] && return 0; done
  return 1
}
t0=$(date +%s)
until rows; do
  [ $(($(date +%s) - t0)) -ge 300 ] && break
  sleep 0.2
done
if rows; then
  first=$(head -1 "$run/master.endpoint")
  case "$first" in tcp://"$(tb_addr 1)":*) pass "the master on evn1 advertises $first" ;;
    *) fail "master.endpoint is $first, not evn1's address $(tb_addr 1)" ;; esac
  in_ctl scontrol requeue "$mjob"
  say "requeued master job $mjob"
  st=$(wait_state "$mjob" 400 "${final_states[@]}")
  wst_ok=1
  for task in 0 1; do
    wst=$(wait_state "${wjob}_$task" 120 "${final_states[@]}") || wst_ok=0
    [ "$wst" = COMPLETED ] || wst_ok=0
  done
  restarts=$(job_field "$mjob" Restarts)
  if [ "$st" = COMPLETED ] && [ "${restarts:-0}" -ge 1 ] && grep -q ": resume " "$tmp/master.slurm.out"; then
    pass "master job $mjob requeued, resumed on $(job_field "$mjob" NodeList) and COMPLETED (Restarts=$restarts)"
  else
    fail "master job $mjob $st Restarts=${restarts:-?}: $(tail -n 20 "$tmp/master.slurm.out")"
  fi
  if [ "$wst_ok" = 1 ] && grep -q "reconnecting\|connecting to tcp://$(tb_addr 1)" "$tmp/workers-0.slurm.out"; then
    pass "worker array $wjob ($(job_field "${wjob}_0" NodeList), $(job_field "${wjob}_1" NodeList)) served both masters and COMPLETED"
  else
    fail "worker array $wjob: $(tail -n 8 "$tmp"/workers-*.slurm.out)"
  fi
  joined=$(grep -c "joined" "$run/log/master.log")
  [ "$joined" -ge 2 ] && grep -q "with CURVE" "$run/log/master.log" && pass "workers joined across the network with CURVE ($joined joins)" \
    || fail "no remote workers joined with CURVE"
  if [ -s "$run/results/evolution.csv" ] && diff -r -x parts "$tmp/local/results" "$run/results" > "$tmp/diff" 2>&1; then
    pass "results/ byte-identical to the local run"
  else
    fail "results/ differ from the local run: $(head -c 600 "$tmp/diff")"
  fi
else
  fail "evolution never wrote rows: master $(job_field "$mjob" JobState), $(tail -5 "$tmp/master.slurm.out")"
fi
in_ctl scancel "$mjob" "$wjob" 2> /dev/null
say "done with $failures failure(s)"
[ "$failures" -eq 0 ]
