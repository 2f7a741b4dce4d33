#!/usr/bin/env bash
# The measured projection of a paper-scale run (README "Cost of a paper-scale run"):
#   1. runs bench/cost/reuse_measurement.textproto (the paper's rates, a shorter run; resumes if
#      interrupted) with local workers, writing RUN_DIR/usage.textproto;
#   2. prints `evosig-master plan --preset paper --run RUN_DIR` (reuse share, steps per evaluation and
#      death saving measured in that run, cost calibrated on this machine).
# Usage: bench/cost/measure_cost.sh [RUN_DIR] [CALIBRATE_SECONDS]   (default runs/cost-measurement, 60)
set -euo pipefail
cd "$(dirname "$0")/../.."
run_dir=${1:-runs/cost-measurement}
calibrate=${2:-60}
master=build/master/evosig-master
[ -x "$master" ] || { echo "build first: cmake -S . -B build && cmake --build build -j" >&2; exit 1; }
if [ -f "$run_dir/config.textproto" ]; then
  [ -f "$run_dir/usage.textproto" ] && grep -q '^finished: true' "$run_dir/usage.textproto" || \
    "$master" resume "$run_dir" --no-report
else
  "$master" run --config bench/cost/reuse_measurement.textproto --out "$run_dir" --no-report
fi
"$master" plan --preset paper --run "$run_dir" --calibrate "$calibrate"
