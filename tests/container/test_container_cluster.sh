#!/usr/bin/env bash
# A cluster in containers: one master container and three worker containers of the image
# (deploy/docker/Dockerfile, built by the CTest fixture container_image) on a podman network of the
# test's own, CURVE on, the keys given to the containers as podman secrets; the smoke experiment.
#
#   tests/container/test_container_cluster.sh BUILD_DIR
#
#   1. clean: master and 3 workers run smoke to the end; results/ must equal a local run's (host
#      binaries, loopback) byte for byte, with the same number of evaluations, and every worker
#      must exit 0 when the run is finished;
#   2. faults: once evolution has written rows a worker container is SIGKILLed (podman kill), then
#      the master container is stopped (podman stop: SIGTERM) after more rows; it must checkpoint and
#      exit 0 without results; a new master container runs `resume` on the same run directory under
#      the same network name; both surviving workers were told of the restart, those that reconnect
#      by themselves (at least one; how many before the short resumed run ends depends on the
#      machine and on DNS, see check_workers_rejoined) are told to stop at its end; results/ must
#      again equal the local run's.
# Waits for events (files, container states, log lines), never for fixed times. Needs root,
# podman, runc, netavark, aardvark-dns (deploy/install-deps.sh). Removes every container, network
# and secret it made, on failure too (tests/container/common.sh).
set -uo pipefail
NAME=container-cluster
. "$(dirname "$0")/common.sh"
ct_setup "${1:-}"
podman image exists "$CT_IMAGE" || fatal "no image $CT_IMAGE: run tests/container/test_image.sh $build (CTest container_image)"

ct_reference
ct_keys "$tmp/keys"
for f in master.key master.pub worker.key worker.pub; do
  podman secret create "$ct_id-$f" "$tmp/keys/$f" > /dev/null || fatal "podman secret $f not created"
  ct_secrets+=("$ct_id-$f")
done
net=$ct_id
ct_network "$net"

secret() {  # secret FILE: --secret option mounting our secret FILE at /run/secrets/FILE for user 10001
  echo "--secret=$ct_id-$1,target=$1,uid=10001,gid=10001,mode=0400"
}

# The master's keys come from the secrets into RUN_DIR/keys (where the master reads them), as the
# Kubernetes master does from its Secret volume; then the master runs as PID 1 (exec) and gets
# podman stop's SIGTERM itself.
start_master() {  # start_master CASE run|resume
  local dir=$tmp/$1 cmd
  if [ "$2" = run ]; then
    cmd=(run --config /etc/evosig/experiment.textproto --out /data/run)
  else
    cmd=(resume /data/run)
  fi
  podman run -d --name "$ct_id-$1-master" --label "evosig-test=$ct_id" \
    --network "$net" --network-alias evosig-master --stop-timeout 60 \
    "$(secret master.key)" "$(secret master.pub)" "$(secret worker.pub)" \
    -v "$dir:/data" -v "$tmp/smoke.textproto:/etc/evosig/experiment.textproto:ro" \
    "$CT_IMAGE" bash -c 'set -e
      mkdir -p /data/run/keys/authorized && chmod 700 /data/run/keys
      install -m 600 /run/secrets/master.key /data/run/keys/master.key
      install -m 644 /run/secrets/master.pub /data/run/keys/master.pub
      install -m 644 /run/secrets/worker.pub /data/run/keys/authorized/container-worker.pub
      exec evosig-master "$@" --bind "tcp://*:5555" --curve --local-workers 0 --no-report' \
    master "${cmd[@]}" > /dev/null 2>> "$tmp/podman.err" || fatal "$1: the master container did not start: $(tail -3 "$tmp/podman.err")"
}
start_worker() {  # start_worker CASE N
  podman run -d --name "$ct_id-$1-w$2" --label "evosig-test=$ct_id" --network "$net" \
    "$(secret master.pub)" "$(secret worker.key)" "$CT_IMAGE" \
    evosig-worker --connect tcp://evosig-master:5555 --master-key /run/secrets/master.pub \
    --key /run/secrets/worker.key --capacity 2 --max-silence 300 > /dev/null 2>> "$tmp/podman.err" \
    || fatal "$1: worker container $2 did not start: $(tail -3 "$tmp/podman.err")"
}
wait_master() {  # wait_master CASE: until the master container exits (a hung one fails after 900 s)
  wait_for 900 exited "$ct_id-$1-master" || { fail "$1: the master is still $(container_state "$ct_id-$1-master") after 900 s"; return 1; }
  podman logs "$ct_id-$1-master" > "$tmp/$1.master.out" 2>&1
  return "$(container_exit "$ct_id-$1-master")"
}
check_workers_done() {  # check_workers_done CASE N...: those workers exit 0 once the run is finished
  local w
  for w in "${@:2}"; do
    if wait_for 120 exited "$ct_id-$1-w$w" && [ "$(container_exit "$ct_id-$1-w$w")" = 0 ]; then
      pass "$1: worker container $w exited 0 at the end of the run"
    else
      fail "$1: worker container $w: $(container_state "$ct_id-$1-w$w"), exit $(container_exit "$ct_id-$1-w$w"): $(podman logs "$ct_id-$1-w$w" 2>&1 | tail -3)"
    fi
  done
}
# check_workers_rejoined CASE N...: after a restart, every worker was told of it; those that rejoined
# the resumed master were told to stop at its end and exited 0; at least one rejoined. How many make
# it before a short resumed run ends depends on the machine and on aardvark-dns reloads caused by the
# other container tests (docs/deployment.md); ReconnectTest checks how soon a worker finds a master
# that came back. One that did not is still waiting, alive, and is stopped here.
check_workers_rejoined() {
  local w log rejoined=0
  for w in "${@:2}"; do
    log=$(podman logs "$ct_id-$1-w$w" 2>&1)
    if ! grep -q "the master is restarting" <<< "$log"; then
      fail "$1: worker container $w was not told of the restart: $(tail -3 <<< "$log")"
    elif wait_for 60 exited "$ct_id-$1-w$w"; then
      log=$(podman logs "$ct_id-$1-w$w" 2>&1)
      if [ "$(container_exit "$ct_id-$1-w$w")" = 0 ] && grep -q "the master asked this worker to stop" <<< "$log"; then
        rejoined=$((rejoined + 1))
        pass "$1: worker container $w rejoined the resumed master, was told to stop and exited 0"
      else
        fail "$1: worker container $w exited $(container_exit "$ct_id-$1-w$w"): $(sed -n '/the master is restarting/,$p' <<< "$log" | tail -15)"
      fi
    elif [ "$(container_state "$ct_id-$1-w$w")" = running ]; then
      log=$(podman logs "$ct_id-$1-w$w" 2>&1)  # as it is now, a minute after the run's end
      say "$1: worker container $w did not rejoin before the resumed run ended; still waiting: $(sed -n '/the master is restarting/,$p' <<< "$log" | head -12)"
      podman stop -t 10 "$ct_id-$1-w$w" > /dev/null
    else
      fail "$1: worker container $w is $(container_state "$ct_id-$1-w$w")"
    fi
  done
  [ "$rejoined" -ge 1 ] && pass "$1: $rejoined worker(s) rejoined the resumed master by name" \
    || fail "$1: no worker rejoined the resumed master"
}
prepare_case() {  # a run directory on the host, writable by the image's user
  mkdir -p "$tmp/$1"
  chown 10001:10001 "$tmp/$1"
}

# ---- 1. clean run --------------------------------------------------------------------------------
say "clean: a master and 3 worker containers on network $net"
prepare_case clean
start_master clean run
for w in 1 2 3; do start_worker clean "$w"; done
if wait_master clean; then
  pass "clean: the master container exited 0"
  joined=$(grep -c "joined" "$tmp/clean/run/log/master.log" 2> /dev/null)
  [ "${joined:-0}" -ge 3 ] && grep -q "CURVE" "$tmp/clean/run/log/master.log" \
    && pass "clean: 3 workers joined over CURVE" || fail "clean: $joined worker(s) joined, or not over CURVE"
  check_workers_done clean 1 2 3
else
  fail "clean: the master container failed: $(tail -5 "$tmp/clean.master.out")"
fi
compare clean "$tmp/clean/run"

# ---- 2. a worker killed, the master stopped and resumed ------------------------------------------
say "faults: the same, a worker killed and the master stopped (SIGTERM) and resumed"
prepare_case faults
dir=$tmp/faults/run
start_master faults run
for w in 1 2 3; do start_worker faults "$w"; done
wait_for 600 evolution_rows "$dir" 1 || fatal "faults: evolution never wrote rows"
podman kill -s KILL "$ct_id-faults-w2" > /dev/null || fail "faults: podman kill of worker 2 failed"
say "faults: worker container 2 killed"
wait_for 120 grep -q "lost worker" "$dir/log/master.log" && pass "faults: the master noticed the lost worker" \
  || fail "faults: the master did not notice the killed worker"
# Stop the master in the middle of the run: after a few more generations, before the results.
wait_for 600 evolution_rows "$dir" 3 || fatal "faults: evolution stalled after the worker was killed"
if [ -s "$dir/results/evolution.csv" ]; then
  fail "faults: the run finished before the master could be stopped mid-run"
else
  podman stop -t 60 "$ct_id-faults-master" > /dev/null
  podman logs "$ct_id-faults-master" > "$tmp/faults.stopped.out" 2>&1
  code=$(container_exit "$ct_id-faults-master")
  if [ "$code" = 0 ] && grep -q "stopped by a signal after a checkpoint" "$dir/log/master.log" \
    && [ ! -e "$dir/results/evolution.csv" ]; then
    pass "faults: the master checkpointed on SIGTERM and exited 0 mid-run (checkpoint $(newest_checkpoint "$dir"))"
  else
    fail "faults: the stopped master exited $code: $(tail -3 "$tmp/faults.stopped.out")"
  fi
  podman rm "$ct_id-faults-master" > /dev/null
  start_master faults resume
  if wait_master faults; then
    pass "faults: the resumed master container exited 0"
    grep -q "resuming from checkpoint" "$dir/log/master.log" && pass "faults: the new master container resumed" \
      || fail "faults: the new master did not resume"
    check_workers_rejoined faults 1 3
  else
    fail "faults: the resumed master failed: $(tail -5 "$tmp/faults.master.out")"
  fi
fi
compare faults "$dir"

say "done with $failures failure(s)"
[ "$failures" -eq 0 ]
