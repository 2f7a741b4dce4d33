# Sourced by the shell tests that start real processes as root (tests/netns/test_netns.sh,
# deploy/slurm/test_slurm.sh, deploy/slurm/test_slurm_multinode.sh, tests/container/common.sh):
# the log prefix, PASS/FAIL lines and their count, the root and tool checks, and waits for events.
#
# The sourcing script sets NAME (its log prefix) first and ends with `[ "$failures" -eq 0 ]`.

t_start=$(date +%s)
failures=0
say() { echo "[$NAME $(($(date +%s) - t_start))s] $*"; }
pass() { echo "PASS: $*"; }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
fatal() { echo "FAIL: $*"; exit 1; }

require_root() {  # require_root WHY
  [ "$(id -u)" -eq 0 ] || fatal "must run as root ($1)"
}
require_tools() {  # require_tools TOOL...: each on PATH, or the package list that has it is named
  local tool
  for tool; do
    command -v "$tool" > /dev/null || fatal "$tool is missing: run deploy/install-deps.sh"
  done
}

wait_for() {  # wait_for LIMIT_S CMD...: until CMD succeeds; the limit only catches a hung test
  local limit=$1 t0
  shift
  t0=$(date +%s)
  until "$@"; do
    [ $(($(date +%s) - t0)) -ge "$limit" ] && return 1
    sleep 0.2
  done
}
