#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the demo.
# Until the master lands (issue 4) the demo evaluates the hand-designed tripod and one random genome
# of each encoding, writing results and traces to runs/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
out=${1:-runs/demo}
mkdir -p "$out"
worker=build/worker/evosig-worker
$worker eval --genome tests/data/tripod_direct.json --trace "$out/tripod_trace.csv" > "$out/tripod_result.json"
echo "tripod (direct): $(grep -E '"forward_displacement"' "$out/tripod_result.json")"
for e in direct cpg cpg-fb ann supg; do
  $worker eval --encoding "$e" --random-genome --seed 1 --save-genome "$out/random_$e.genome.json" \
    --trace "$out/random_${e}_trace.csv" > "$out/random_$e.result.json"
  echo "random $e: $(grep -E '"forward_displacement"' "$out/random_$e.result.json") $(grep -E '"dead"' "$out/random_$e.result.json")"
done
echo "results and traces in $out/"
