#!/usr/bin/env bash
# The cluster across hosts: a master and workers in network namespaces (tests/netns/testbed.sh), with
# CURVE on as on a real cluster, against a loopback reference run of the same config.
#
#   tests/netns/test_netns.sh BUILD_DIR SCENARIO...
#
# Scenarios (each compares results/ byte for byte with the reference and the number of evaluations):
#   delay       3 worker hosts behind 50 ms +- 10 ms each way and 1 % loss; the same 3 hosts without
#               delay; prints both throughputs (the credit window must hide the latency);
#   partition   a worker host cut off for longer than the liveness, then back: the master forgets it
#               and re-sends its tasks, its late results are dropped, it rejoins;
#   master-link the master's link down (EVOSIG_NETNS_MASTER_DOWN seconds, default 5; 60 for the full
#               variant): every worker is lost, waits, reconnects; nothing is lost;
#   master-move the master SIGKILLed after a checkpoint and resumed on another host (another
#               address); workers started with --endpoint-file follow the rendezvous file.
# Waits for events (files, log lines), never for fixed times; the only sleeps are the link-down
# durations the scenarios are about. EVOSIG_NETNS_KEEP=1 keeps the temp dir; EVOSIG_NETNS_CONFIG adds
# config lines (below).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(realpath -m "${1:?usage: test_netns.sh BUILD_DIR SCENARIO...}")
shift
master_bin=$build/master/evosig-master
worker_bin=$build/worker/evosig-worker
NAME=netns
source "$here/../support/shell_test.sh"

require_root "creates network namespaces"
[ -x "$master_bin" ] && [ -x "$worker_bin" ] || fatal "no binaries in $build"
require_tools ip
[ -c /dev/net/tun ] || fatal "/dev/net/tun is missing (the testbed's links are TAP devices)"

tmp=$(mktemp -d /tmp/evosig-netns-test.XXXXXX)
source "$here/testbed.sh"
tb_on_exit() {
  if [ "${EVOSIG_NETNS_KEEP:-0}" = 1 ] || [ "$failures" -ne 0 ]; then echo "logs kept in $tmp"; else rm -rf "$tmp"; fi
}
trap 'tb_on_exit' EXIT

# Short liveness (1.5 s) so that faults are noticed quickly; the smoke experiment.
config=$tmp/netns.textproto
cat > "$config" << 'EOF'
preset: "smoke"
cluster { heartbeat_interval_ms: 250 liveness: 6 }
EOF
# EVOSIG_NETNS_CONFIG: more config lines, by hand (e.g. 'replicates: 4', more jobs at once for the
# delay scenario's throughput).
[ -z "${EVOSIG_NETNS_CONFIG:-}" ] || echo "$EVOSIG_NETNS_CONFIG" >> "$config"

evolution_rows() {  # evolution_rows DIR N: some run has written N generations
  local f
  for f in "$1"/results/parts/evolution_*.csv; do [ -f "$f" ] && [ "$(wc -l < "$f")" -gt "$2" ] && return 0; done
  return 1
}
newest_checkpoint() { ls "$1/checkpoint" 2> /dev/null | sed -n 's/^ckpt-\([0-9]*\)\.pb$/\1/p' | sort -n | tail -1; }
newer_checkpoint() { [ "$(newest_checkpoint "$1")" -gt "$2" ]; }
count() { grep -c -- "$2" "$1" 2> /dev/null || true; }
at_least() { [ "$(count "$1" "$2")" -ge "$3" ]; }
evaluations() { sed -n 's/.*all stages finished: \([0-9]*\) evaluations.*/\1/p' "$1" | tail -1; }
rate() { sed -n 's/.*all stages finished: .*; this session [0-9]* in [0-9.]* s (\([0-9.]*\) evals\/s).*/\1/p' "$1" | tail -1; }

compare() {  # compare NAME DIR
  local name=$1 dir=$2
  if [ ! -s "$dir/results/evolution.csv" ]; then
    fail "$name: no results (see $dir/log)"
    return
  fi
  if ! diff -r -x parts "$tmp/reference/results" "$dir/results" > "$tmp/$name.diff" 2>&1; then
    fail "$name: results differ from the loopback run: $(head -c 600 "$tmp/$name.diff")"
  elif [ "$(evaluations "$dir/log/master.log")" != "$(evaluations "$tmp/reference/log/master.log")" ]; then
    fail "$name: $(evaluations "$dir/log/master.log") evaluations, the loopback run made $(evaluations "$tmp/reference/log/master.log")"
  else
    pass "$name: results/ byte-identical to the loopback run, same number of evaluations"
  fi
}

# A run directory with an authorized worker key, ready for `run --curve`.
prepare() {
  mkdir -p "$1/keys/authorized"
  chmod 700 "$1/keys"
  "$worker_bin" keygen --out "$1/keys/netns-worker" > /dev/null
  cp "$1/keys/netns-worker.pub" "$1/keys/authorized/"
}
start_master() {  # start_master HOST DIR run|resume
  local args=(--bind 'tcp://*:0' --curve --local-workers 0 --no-report)
  if [ "$3" = run ]; then
    tb_spawn "$1" "$2.master.out" "$master_bin" run --config "$config" --out "$2" "${args[@]}"
  else
    tb_spawn "$1" "$2.master.out" "$master_bin" resume "$2" "${args[@]}"
  fi
  master_pid=$TB_PID
}
start_worker() {  # start_worker HOST DIR NAME [ARGS...]: a CURVE worker that reads the rendezvous file
  local host=$1 dir=$2 name=$3
  shift 3
  tb_spawn "$host" "$dir.$name.log" "$worker_bin" --endpoint-file "$dir/master.endpoint" \
    --master-key "$dir/keys/master.pub" --key "$dir/keys/netns-worker.key" --max-silence 300 "$@"
  worker_pid=$TB_PID
}
wait_master() {  # wait_master NAME: the master's exit code (a hung master fails after 600 s)
  local waited=0
  while kill -0 "$master_pid" 2> /dev/null && [ "$waited" -lt 6000 ]; do sleep 0.1; waited=$((waited + 1)); done
  wait "$master_pid"
}

say "reference: loopback run with 2 local workers"
"$master_bin" run --config "$config" --out "$tmp/reference" --local-workers 2 --no-report > "$tmp/reference.out" 2>&1 \
  || fatal "the loopback reference run failed (see $tmp/reference.out)"
say "reference: $(evaluations "$tmp/reference/log/master.log") evaluations, $(rate "$tmp/reference/log/master.log") evals/s"

# Three worker hosts, one worker each (capacity 4: 1 + RTT / evaluation time would be enough).
run_three_hosts() {  # run_three_hosts NAME LINK_SPEC
  local name=$1 dir=$tmp/$1
  prepare "$dir"
  tb_create 0:0:0 "$2" "$2" "$2" || fatal "$name: testbed not created"
  start_master 0 "$dir" run
  wait_for 30 test -s "$dir/master.endpoint" || fatal "$name: no master.endpoint"
  for h in 1 2 3; do start_worker "$h" "$dir" "w$h" --capacity 4; done
  wait_master || fail "$name: the master failed: $(tail -5 "$dir.master.out")"
  tb_destroy
  compare "$name" "$dir"
  say "$name: $(rate "$dir/log/master.log") evals/s"
}

scenario_delay() {
  run_three_hosts nodelay 0:0:0
  run_three_hosts delay 50:10:0.01
  local fast slow
  fast=$(rate "$tmp/nodelay/log/master.log")
  slow=$(rate "$tmp/delay/log/master.log")
  say "throughput: $fast evals/s without delay, $slow evals/s with 50+-10 ms each way and 1 % loss" \
    "($(/usr/bin/python3 -c "print(f'{100 * $slow / $fast:.0f}')" 2> /dev/null) %)"
  grep -q "worker .* joined" "$tmp/delay/log/master.log" && grep -q "CURVE" "$tmp/delay/log/master.log" \
    || fail "delay: workers did not join over CURVE"
}

scenario_partition() {
  local dir=$tmp/partition
  prepare "$dir"
  tb_create 0:0:0 0:0:0 || fatal "partition: testbed not created"
  start_master 0 "$dir" run
  wait_for 30 test -s "$dir/master.endpoint" || fatal "partition: no master.endpoint"
  start_worker 1 "$dir" w1a
  local a=$worker_pid
  start_worker 1 "$dir" w1b
  local b=$worker_pid
  wait_for 120 evolution_rows "$dir" 1 || fatal "partition: evolution never wrote rows"
  tb_link 1 down
  say "partition: host 1 cut off"
  # The master notices both workers, then the link stays down one more liveness (1.5 s).
  if wait_for 60 at_least "$dir/log/master.log" "silent past its liveness" 2; then
    sleep 1.5
  else
    fail "partition: the master did not notice the partition"
  fi
  tb_link 1 up
  say "partition: host 1 back"
  wait_master || fail "partition: the master failed: $(tail -5 "$dir.master.out")"
  local resent
  resent=$(sed -n 's/.*silent past its liveness); \([0-9]*\) task(s) to send again.*/\1/p' "$dir/log/master.log" \
    | awk '{s += $1} END {print s + 0}')
  [ "$resent" -gt 0 ] && pass "partition: $resent task(s) of the lost workers sent again" \
    || fail "partition: no tasks were re-sent"
  for p in "$a" "$b"; do
    [ "$(count "$dir/log/master.log" ":$p joined")" -ge 2 ] && pass "partition: worker $p rejoined" \
      || fail "partition: worker $p did not rejoin: $(grep ":$p " "$dir/log/master.log" | tail -3)"
  done
  tb_destroy
  compare partition "$dir"
}

scenario_master_link() {
  local dir=$tmp/master-link down=${EVOSIG_NETNS_MASTER_DOWN:-5}
  prepare "$dir"
  tb_create 0:0:0 0:0:0 0:0:0 || fatal "master-link: testbed not created"
  start_master 0 "$dir" run
  wait_for 30 test -s "$dir/master.endpoint" || fatal "master-link: no master.endpoint"
  start_worker 1 "$dir" w1
  local a=$worker_pid
  start_worker 2 "$dir" w2
  local b=$worker_pid
  wait_for 120 evolution_rows "$dir" 1 || fatal "master-link: evolution never wrote rows"
  local cut
  cut=$(date +%s)
  tb_link 0 down
  say "master-link: the master's link is down for ${down} s"
  wait_for $((down + 60)) at_least "$dir/log/master.log" "silent past its liveness" 2 \
    || fail "master-link: the master did not lose its workers"
  local left=$((down - ($(date +%s) - cut)))
  [ "$left" -gt 0 ] && sleep "$left"
  tb_link 0 up
  say "master-link: the master's link is back"
  wait_master || fail "master-link: the master failed: $(tail -5 "$dir.master.out")"
  for p in "$a" "$b"; do
    [ "$(count "$dir/log/master.log" ":$p joined")" -ge 2 ] && pass "master-link: worker $p waited and reconnected" \
      || fail "master-link: worker $p did not reconnect"
  done
  tb_destroy
  compare master-link "$dir"
}

scenario_master_move() {
  local dir=$tmp/master-move
  prepare "$dir"
  tb_create 0:0:0 0:0:0 0:0:0 0:0:0 || fatal "master-move: testbed not created"
  start_master 0 "$dir" run
  wait_for 30 test -s "$dir/master.endpoint" || fatal "master-move: no master.endpoint"
  local first
  first=$(head -1 "$dir/master.endpoint")
  start_worker 2 "$dir" w2
  start_worker 3 "$dir" w3
  # Kill right after a checkpoint that holds finished evaluations (the first is written at the start).
  wait_for 120 evolution_rows "$dir" 1 || fatal "master-move: evolution never wrote rows"
  local n
  n=$(newest_checkpoint "$dir")
  wait_for 60 newer_checkpoint "$dir" "$n" || fail "master-move: no checkpoint after checkpoint $n"
  kill -KILL "$master_pid"
  wait "$master_pid" 2> /dev/null
  n=$(newest_checkpoint "$dir")
  say "master-move: master on $first killed (newest checkpoint $n); resuming on host 1"
  start_master 1 "$dir" resume
  wait_for 30 grep -q "$(tb_addr 1)" "$dir/master.endpoint" || fail "master-move: the endpoint did not move"
  wait_master || fail "master-move: the resumed master failed: $(tail -5 "$dir.master.out")"
  for w in w2 w3; do
    grep -q "endpoint is now tcp://$(tb_addr 1)" "$dir.$w.log" && pass "master-move: $w followed the master to $(tb_addr 1)" \
      || fail "master-move: $w did not follow: $(tail -3 "$dir.$w.log")"
  done
  grep -q "resuming from checkpoint" "$dir/log/master.log" || fail "master-move: the master did not resume"
  tb_destroy
  compare master-move "$dir"
}

for s in "$@"; do
  case "$s" in
    delay) scenario_delay ;;
    partition) scenario_partition ;;
    master-link) scenario_master_link ;;
    master-move) scenario_master_move ;;
    *) fatal "unknown scenario $s" ;;
  esac
done
say "done with $failures failure(s)"
[ "$failures" -eq 0 ]
