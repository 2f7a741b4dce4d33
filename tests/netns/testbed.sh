# A test cluster of hosts on one machine, sourced by the namespace tests (bash, as root):
#
#   source tests/netns/testbed.sh
#   tb_create SPEC...        one host per SPEC "DELAY_MS:JITTER_MS:LOSS" (e.g. 0:0:0, 50:10:0.01)
#   tb_exec I CMD...         run CMD in host I (foreground)
#   tb_spawn I LOG CMD...    start CMD in host I in the background; its pid is in $TB_PID
#   tb_link I up|down        plug or cut host I's link
#   tb_addr I                host I's address (10.213.0.I+1)
#
# Every host is a network namespace with one interface on a private 10.213.0.0/24. The hosts are
# joined by linkemu.py, a userspace hub in a namespace of its own that adds each host's delay, jitter
# and loss (netem's job, done in userspace because not every kernel has sch_netem). Nothing is
# created in, or sent to, the machine's own namespace. Names carry a per-run id, so parallel runs do
# not collide. tb_destroy (installed as an EXIT/INT/TERM trap by tb_create) stops every process
# the testbed started and deletes the namespaces, also when the test fails or is interrupted.

TB_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
TB_ID=$(printf '%05d' $(( ($$ * 7 + RANDOM) % 100000 )))
TB_NS=()
TB_TAP=()
TB_PIDS=()
TB_EMU_PID=""
TB_PID=""
TB_TMP=""

tb_ns() { echo "evt${TB_ID}-h$1"; }
tb_addr() { echo "10.213.0.$(( $1 + 1 ))"; }

tb_destroy() {
  local rc=$? ns p
  set +e
  # Every process inside our namespaces was started by this testbed.
  for p in "${TB_PIDS[@]}"; do kill -CONT "$p" 2> /dev/null; kill -TERM "$p" 2> /dev/null; done
  for ns in "${TB_NS[@]}"; do
    for p in $(ip netns pids "$ns" 2> /dev/null); do kill -TERM "$p" 2> /dev/null; done
  done
  for _ in $(seq 1 50); do
    local alive=0
    for ns in "${TB_NS[@]}" "evt${TB_ID}-sw"; do [ -n "$(ip netns pids "$ns" 2> /dev/null)" ] && alive=1; done
    [ "$alive" = 0 ] && break
    sleep 0.1
  done
  for ns in "${TB_NS[@]}" "evt${TB_ID}-sw"; do
    for p in $(ip netns pids "$ns" 2> /dev/null); do kill -KILL "$p" 2> /dev/null; done
  done
  [ -n "$TB_EMU_PID" ] && wait "$TB_EMU_PID" 2> /dev/null
  for ns in "${TB_NS[@]}" "evt${TB_ID}-sw"; do ip netns del "$ns" 2> /dev/null; done
  [ -n "$TB_TMP" ] && rm -rf "$TB_TMP"
  TB_NS=() TB_TAP=() TB_PIDS=() TB_EMU_PID="" TB_TMP=""
  return "$rc"
}

tb_create() {
  trap 'tb_destroy; tb_on_exit' EXIT
  trap 'exit 130' INT TERM
  TB_TMP=$(mktemp -d /tmp/evosig-testbed.XXXXXX)
  TB_ID=$(printf '%05d' $(( (10#$TB_ID * 31 + RANDOM) % 100000 )))  # 10#: "09800" is not octal
  local sw="evt${TB_ID}-sw" ports=() i=0 spec
  ip netns add "$sw" || return 1
  TB_NS=() TB_TAP=() TB_PIDS=()
  for spec in "$@"; do
    local ns
    ns=$(tb_ns "$i")
    ip netns add "$ns" || return 1
    TB_NS+=("$ns")
    TB_TAP+=("et${TB_ID}h$i")
    ports+=("et${TB_ID}h$i:$ns:$spec")
    i=$((i + 1))
  done
  ip netns exec "$sw" /usr/bin/python3 "$TB_DIR/linkemu.py" --ready "$TB_TMP/emu.ready" --seed "$((10#$TB_ID))" \
    "${ports[@]}" > "$TB_TMP/linkemu.log" 2>&1 &
  TB_EMU_PID=$!
  for _ in $(seq 1 100); do [ -s "$TB_TMP/emu.ready" ] && break; kill -0 "$TB_EMU_PID" 2> /dev/null || break; sleep 0.1; done
  [ -s "$TB_TMP/emu.ready" ] || { cat "$TB_TMP/linkemu.log"; return 1; }
  for i in "${!TB_NS[@]}"; do
    ip -n "${TB_NS[$i]}" link set lo up
    ip -n "${TB_NS[$i]}" addr add "$(tb_addr "$i")/24" dev "${TB_TAP[$i]}"
    ip -n "${TB_NS[$i]}" link set "${TB_TAP[$i]}" up
  done
}

tb_exec() {
  local i=$1
  shift
  tb_enter "$i" "$@"
}

tb_spawn() {
  local i=$1 log=$2
  shift 2
  # nsenter itself, not through a function: a backgrounded function is a subshell with its own pid.
  nsenter --net="/run/netns/${TB_NS[$i]}" "$@" >> "$log" 2>&1 &
  TB_PID=$!
  TB_PIDS+=("$TB_PID")
}

# Only the network namespace changes (nsenter, not `ip netns exec`, which also mounts a fresh /sys
# and so hides /sys/fs/cgroup from daemons such as slurmd). nsenter execs CMD: same pid.
tb_enter() {
  local i=$1
  shift
  nsenter --net="/run/netns/${TB_NS[$i]}" "$@"
}

tb_link() { ip -n "${TB_NS[$1]}" link set "${TB_TAP[$1]}" "$2"; }

# Hook for the test's own cleanup (runs after tb_destroy); the test may redefine it.
tb_on_exit() { :; }
