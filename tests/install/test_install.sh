#!/usr/bin/env bash
# The installed programs work on their own: `cmake --install` into a fresh prefix, then the installed
# master runs the smoke experiment with its installed worker and writes the report with the installed
# script (not the source tree's). Usage: test_install.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
work=$(mktemp -d /tmp/evosig_install_XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for f in bin/evosig-master bin/evosig-worker share/evosig/make_report.py share/evosig/replays.py share/evosig/paper_numbers.json; do
  [ -e "$work/prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
unset EVOSIG_REPORT_SCRIPT
# Run from an unrelated directory so nothing is found relative to the source or build tree.
(cd "$work" && "$work/prefix/bin/evosig-master" run --preset smoke --out "$work/run" --local-workers 2) > "$work/run.log" 2>&1 \
  || { echo "FAIL: installed master exited $?"; tail -20 "$work/run.log"; exit 1; }
[ -s "$work/run/report/index.html" ] || { echo "FAIL: no report"; tail -20 "$work/run.log"; exit 1; }
grep -q "replay-canvas" "$work/run/report/index.html" \
  || { echo "FAIL: the report has no 3-D replays (the installed replays.py?)"; exit 1; }
grep -q "report: .*$work/prefix/share/evosig/make_report.py" "$work/run/log/master.log" \
  || { echo "FAIL: the report did not use the installed script"; grep "report:" "$work/run/log/master.log"; exit 1; }
grep -q "$work/prefix/bin/evosig-worker" "$work/run/log/master.log" \
  || { echo "FAIL: the local workers were not the installed ones"; grep -i "worker" "$work/run/log/master.log" | head -3; exit 1; }
echo "install: binaries, report script and a smoke run with its report from $work/prefix: ok"
