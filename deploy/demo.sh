#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the demo experiment (every stage of all
# five encodings, with one local worker per core), ending with the report.
# Usage: deploy/demo.sh [RUN_DIR]   (default runs/demo; an existing run there is resumed)
# While it runs, `build/master/evosig-master status RUN_DIR` shows its progress from any shell.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
out=${1:-runs/demo}
if [ -e "$out/config.textproto" ]; then
  build/master/evosig-master resume "$out"
else
  build/master/evosig-master run --preset demo --out "$out"
fi
echo "report: $out/report/index.html (section 7 plays every champion in 3-D)"
echo "follow a run from another shell: build/master/evosig-master status $out"
