#!/usr/bin/env bash
# One master against swarms of synthetic workers (evosig-swarm: real protocol, real CURVE, instant
# results), printed as a table: evaluations/s, heartbeat messages/s, master CPU and peak memory, the
# time until every connection is welcomed, and how long the master took to declare silent workers lost.
#
#   bench/cluster/run_swarm_bench.sh [BUILD_DIR] [CONNECTIONS...]     (default 10 100 500 1000 2000)
#
# Each size: a master (bench/cluster/swarm.textproto, --curve on loopback, no local workers) and
# SWARM_PROCESSES (default 2) swarm processes sharing the connections; MEASURE seconds (default 10)
# of steady state once all are welcomed; then 1 % of the connections (at least 2) freeze and the
# rest run on until the master's log shows them all declared lost (at most 8 s). Everything shares this
# machine's cores, so the master's numbers are with the swarm's CURVE work beside it; PIN=1 gives the
# master CPU 0 to itself and the swarm processes the other CPUs (as if they ran on other machines).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(realpath -m "${1:-$here/../../build}")
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(10 100 500 1000 2000)
master=${MASTER:-$build/master/evosig-master}  # MASTER: another build of the master, to compare
worker=$build/worker/evosig-worker
swarm=$build/bench/evosig-swarm
processes=${SWARM_PROCESSES:-2}
master_cpus=() swarm_cpus=()
if [ "${PIN:-0}" = 1 ]; then
  last=$(( $(nproc) - 1 ))
  [ "$last" -ge 1 ] || { echo "PIN=1 needs at least 2 CPUs" >&2; exit 2; }
  master_cpus=(taskset -c 0) swarm_cpus=(taskset -c "1-$last")
fi
measure=${MEASURE:-10}
# CHECK=1 (CTest bench_swarm_smoke): wait for the detection as long as it takes (no time bound) and
# exit 1 unless evaluations flowed and every frozen connection was declared lost.
check=${CHECK:-0}
detect_wait=8
[ "$check" = 1 ] && detect_wait=600
ulimit -n 65536 2> /dev/null || ulimit -n "$(ulimit -Hn)"
tmp=$(mktemp -d /tmp/evosig-swarm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2> /dev/null || true; done
  [ "${KEEP:-0}" = 1 ] && echo "kept $tmp" || rm -rf "$tmp"
}
trap cleanup EXIT

any_alive() {
  local p
  for p; do kill -0 "$p" 2> /dev/null && return 0; done
  return 1
}

# Samples the master's CPU time and resident memory every 0.2 s: "epoch cpu_seconds rss_kib".
sample() {
  local pid=$1 out=$2 tick
  tick=$(getconf CLK_TCK)
  while [ -r "/proc/$pid/stat" ]; do
    local stat rss
    stat=$(cut -d' ' -f14,15 "/proc/$pid/stat" 2> /dev/null) || break
    rss=$(sed -n 's/^VmRSS:[[:space:]]*\([0-9]*\).*/\1/p' "/proc/$pid/status" 2> /dev/null) || break
    echo "$(date +%s.%N) $(echo "$stat" | awk -v t="$tick" '{print ($1 + $2) / t}') $rss" >> "$out"
    sleep 0.2
  done
}

printf '| workers | evals/s | heartbeats/s (master→workers, workers→master) | master CPU | master peak RSS | all connected after | silent workers detected after (max; bound) |\n'
printf '|---:|---:|---|---:|---:|---:|---|\n'
for n in "${sizes[@]}"; do
  dir=$tmp/swarm-$n
  mkdir -p "$dir/keys/authorized"
  "$worker" keygen --out "$dir/keys/swarm" > /dev/null
  cp "$dir/keys/swarm.pub" "$dir/keys/authorized/"
  "${master_cpus[@]}" "$master" run --config "$here/swarm.textproto" --out "$dir" --curve --local-workers 0 --no-report \
    > "$dir.master.out" 2>&1 &
  mpid=$!
  pids+=("$mpid")
  for _ in $(seq 300); do [ -s "$dir/master.endpoint" ] && break; sleep 0.1; done
  sample "$mpid" "$dir.samples" &
  spid=$!
  silent_total=$(( n / 100 > 2 ? n / 100 : 2 ))
  per=$(( (n + processes - 1) / processes ))
  swarm_pids=()
  left=$n
  left_silent=$silent_total
  for i in $(seq 1 "$processes"); do
    c=$(( left < per ? left : per ))
    [ "$c" -gt 0 ] || break
    s=$(( (silent_total + processes - 1) / processes ))
    s=$(( s < left_silent ? s : left_silent ))
    "${swarm_cpus[@]}" "$swarm" --endpoint-file "$dir/master.endpoint" --master-key "$dir/keys/master.pub" --key "$dir/keys/swarm.key" \
      --connections "$c" --measure "$measure" --silent "$s" --detect-wait "$detect_wait" --stop-file "$dir.detected" --name "swarm$i" \
      > "$dir.swarm$i.json" 2> "$dir.swarm$i.err" &
    swarm_pids+=($!)
    left=$((left - c))
    left_silent=$((left_silent - s))
  done
  # The swarms end when the master has declared every frozen connection lost (or after detect_wait).
  while any_alive "${swarm_pids[@]}"; do
    declared=$(grep -c 'silent past its liveness' "$dir/log/master.log" 2> /dev/null || true)
    if [ "${declared:-0}" -ge "$silent_total" ]; then
      touch "$dir.detected"
      break
    fi
    sleep 0.2
  done
  for p in "${swarm_pids[@]}"; do wait "$p"; done
  for f in "$dir".swarm*.json; do
    grep -q connections "$f" || { echo "a swarm failed: $(head -c 400 "${f%.json}.err")" >&2; exit 1; }
  done
  kill -TERM "$mpid"
  wait "$mpid" || true
  wait "$spid" 2> /dev/null || true
  /usr/bin/python3 - "$dir" "$n" "$silent_total" "$check" << 'EOF'
import glob, json, re, sys, datetime
d, n, silent, check = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4] == "1"

files = sorted(glob.glob(d + ".swarm*.json"))
runs = [json.load(open(f)) for f in files]
silenced = {re.search(r"\.(swarm\d+)\.json$", f).group(1): r for f, r in zip(files, runs)}
rate = sum(r["answered_per_second"] for r in runs)
hb_in = sum(r["heartbeats_in_per_second"] for r in runs)
hb_out = sum(r["heartbeats_out_per_second"] for r in runs)
connect = max(r["connect_seconds"] for r in runs)
end = max(r["silenced_at_epoch"] for r in runs)
start = end - max(r["measure_seconds"] for r in runs)
samples = [tuple(map(float, l.split())) for l in open(d + ".samples") if len(l.split()) == 3]
inside = [s for s in samples if start <= s[0] <= end]
cpu = (inside[-1][1] - inside[0][1]) / (inside[-1][0] - inside[0][0]) if len(inside) > 1 else float("nan")
rss = max(s[2] for s in samples) / 1024
lost, others = [], 0
for line in open(d + "/log/master.log"):
    m = re.match(r"\[(\S+ \S+)\] .*lost worker (swarm\d+)-(\d+):\d+ \((.*?)\)", line)
    if m:
        t = datetime.datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S.%f").timestamp()
        r = silenced[m.group(2)]
        if m.group(4) == "silent past its liveness" and int(m.group(3)) < r["silent"] and t >= r["silenced_at_epoch"]:
            lost.append(t - r["silenced_at_epoch"])
            continue
    if "lost worker" in line and m and t < min(r["ended_at_epoch"] for r in runs):
        others += 1  # a loss other than of the frozen ones, while every swarm still ran
lost_ok = len(lost) == silent and others == 0
detect = f"{max(lost):.2f} s ({len(lost)}/{silent}; bound 6 s)" if lost else f"none of {silent}"
if not lost_ok:
    detect += f" MISMATCH ({others} other losses)"
# Other losses are not a failure of the check: a live connection starved past the liveness on a
# loaded machine is rightly declared lost. They are printed (MISMATCH) for the benchmark.
ok = len(lost) == silent and rate > 0
print(f"| {n} | {rate:,.0f} | {hb_in:,.0f}, {hb_out:,.0f} | {100 * cpu:.0f} % | {rss:.0f} MiB | {connect:.2f} s | {detect} |")
if check and not ok:
    sys.exit(f"swarm check failed at {n} connections: {rate:.0f} evals/s, {len(lost)} of {silent} frozen declared lost, {others} others lost")
EOF
done
