#!/usr/bin/env bash
# Cluster benchmarks, printed as numbers:
#  1. master capacity: evaluations per second one master sustains with workers that answer at once;
#  2. scaling: throughput of real evaluations with 2 local workers over 1.
# Usage: bench/cluster/run_cluster_bench.sh [BUILD_DIR] [SYNTHETIC_WORKERS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
synthetic=${2:-4}
master=$build/master/evosig-master
worker=$build/worker/evosig-worker
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$tmp"' EXIT

rate_of() { grep -o '([0-9.]* evals/s)' "$1/log/master.log" | tail -1 | tr -d '()' | cut -d' ' -f1; }

"$master" run --config "$here/capacity.textproto" --out "$tmp/capacity" --local-workers 0 --no-report \
  > "$tmp/capacity.out" 2>&1 &
mpid=$!
for _ in $(seq 100); do [ -s "$tmp/capacity/master.endpoint" ] && break; sleep 0.1; done
endpoint=$(head -1 "$tmp/capacity/master.endpoint")
for i in $(seq "$synthetic"); do "$worker" --connect "$endpoint" --synthetic --capacity 32 > /dev/null 2>&1 & done
wait $mpid
echo "master capacity: $(rate_of "$tmp/capacity") evaluations/s with $synthetic synthetic workers (capacity 32 each)"

"$master" run --config "$here/scaling.textproto" --out "$tmp/one" --local-workers 1 --no-report > /dev/null 2>&1
"$master" run --config "$here/scaling.textproto" --out "$tmp/two" --local-workers 2 --no-report > /dev/null 2>&1
one=$(rate_of "$tmp/one"); two=$(rate_of "$tmp/two")
echo "real evaluations: 1 worker $one evals/s, 2 workers $two evals/s, speed-up $(echo "scale=3; $two / $one" | bc)"
cmp -s "$tmp/one/results/evolution.csv" "$tmp/two/results/evolution.csv" && echo "results identical with 1 and 2 workers"
