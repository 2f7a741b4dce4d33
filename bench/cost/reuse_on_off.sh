#!/usr/bin/env bash
# Exact reuse changes no result: runs one preset (demo by default) with cluster.reuse_evaluations on
# and off, compares the result trees byte for byte, and prints both runs' evaluations and times.
# Usage: bench/cost/reuse_on_off.sh [PRESET] [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
preset=${1:-demo}
work=${2:-runs/reuse-on-off-$preset}
master=build/master/evosig-master
mkdir -p "$work"
printf 'preset: "%s"\ncluster { reuse_evaluations: false }\n' "$preset" > "$work/off.textproto"
for mode in on off; do
  rm -rf "$work/$mode"
  if [ "$mode" = on ]; then
    "$master" run --preset "$preset" --out "$work/$mode" --no-report 2> "$work/$mode.log"
  else
    "$master" run --config "$work/off.textproto" --out "$work/$mode" --no-report 2> "$work/$mode.log"
  fi
  grep 'all stages finished' "$work/$mode.log" | sed "s/^.*finished: /reuse $mode: /"
done
if diff -r "$work/on/results" "$work/off/results" > "$work/diff.txt"; then
  echo "result trees byte-identical ($(find "$work/on/results" -type f | wc -l) files)"
else
  echo "RESULTS DIFFER: see $work/diff.txt"; exit 1
fi
