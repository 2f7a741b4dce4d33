#!/usr/bin/env bash
# Makes tests/data/demo_run from a finished demo run: what `evosig-master report` needs to write the
# demo's page with every 3-D replay (config, result tables, champions, recovery bests, and the part
# files the replays read their rows from), without the statistics it recomputes. Run it again when
# results or their formats change: bash tests/browser/make_demo_fixture.sh RUN_DIR
set -euo pipefail
run=${1:?usage: make_demo_fixture.sh RUN_DIR (a finished \`evosig-master run --preset demo\`)}
out=$(cd "$(dirname "$0")/../data" && pwd)/demo_run
[ -f "$run/results/champions.csv" ] || { echo "$run is not a finished run" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out/results/parts"
cp "$run/config.textproto" "$out/"
cp -r "$run/results/champions" "$run/results/recovery" "$out/results/"
for table in evolution champions gait_frequency signature recovery recovery_summary; do
  cp "$run/results/$table.csv" "$out/results/"
done
cp "$run"/results/parts/champion_*.csv "$run"/results/parts/recovery_*.csv "$out/results/parts/"
echo "wrote $out ($(du -sh "$out" | cut -f1))"
