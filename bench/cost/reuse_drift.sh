#!/usr/bin/env bash
# The share of evolution's evaluations that reuse skips, by window of generations, per encoding: does
# it drift as populations converge? Runs bench/cost/reuse_drift.textproto with local workers (resumes
# an interrupted one), samples DIR/status.json every 2 s (each encoding's tasks and reused so far)
# and prints a table. One run of each encoding: 100 tasks a generation, so tasks / 100 is the
# generation; a window's share is exact up to one sample's worth of tasks at its edges.
# Usage: bench/cost/reuse_drift.sh [RUN_DIR] [WINDOW_GENERATIONS]   (default runs/reuse-drift, 25)
set -euo pipefail
cd "$(dirname "$0")/../.."
run_dir=${1:-runs/reuse-drift}
window=${2:-25}
master=build/master/evosig-master
[ -x "$master" ] || { echo "build first: cmake -S . -B build && cmake --build build -j" >&2; exit 1; }
samples=$run_dir.status-samples.jsonl
if [ -f "$run_dir/config.textproto" ]; then
  "$master" resume "$run_dir" --no-report &
else
  "$master" run --config bench/cost/reuse_drift.textproto --out "$run_dir" --no-report &
fi
pid=$!
trap 'kill -TERM "$pid" 2> /dev/null || true' INT TERM
while kill -0 "$pid" 2> /dev/null; do
  [ -f "$run_dir/status.json" ] && { tr -d '\n' < "$run_dir/status.json"; echo; } >> "$samples"
  sleep 2
done
wait "$pid"
{ tr -d '\n' < "$run_dir/status.json"; echo; } >> "$samples"
/usr/bin/python3 - "$samples" "$window" << 'PY'
import json, sys
path, window = sys.argv[1], int(sys.argv[2])
series = {}  # encoding -> [(tasks, reused)] in time order
for line in open(path):
    try:
        status = json.loads(line)
    except ValueError:
        continue  # a sample cut by an interruption
    for s in status.get("stages", []):
        if s["stage"] == "evolution":
            series.setdefault(s["encoding"], []).append((int(s.get("tasks", 0)), int(s.get("reused", 0))))
pop = 100
encodings = list(series)
last = max(t for e in encodings for t, _ in series[e]) // pop
edges = list(range(0, last + 1, window))
if edges[-1] != last:
    edges.append(last)
def at(points, tasks):  # reused at the last sample with at most `tasks` tasks
    best = (0, 0)
    for t, r in points:
        if t <= tasks and t >= best[0]:
            best = (t, r)
    return best
print("| generations | " + " | ".join(encodings) + " |")
print("|---|" + "---:|" * len(encodings))
for a, b in zip(edges, edges[1:]):
    cells = []
    for e in encodings:
        t0, r0 = at(series[e], a * pop)
        t1, r1 = at(series[e], b * pop)
        cells.append(f"{100 * (r1 - r0) / (t1 - t0):.1f} %" if t1 > t0 else "-")
    print(f"| {a}-{b} | " + " | ".join(cells) + " |")
cells = []
for e in encodings:
    t, r = series[e][-1]
    cells.append(f"{100 * r / t:.1f} %" if t else "-")
print("| all | " + " | ".join(cells) + " |")
PY
