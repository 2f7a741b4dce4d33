#!/usr/bin/env bash
# The demo's report in a real browser: `evosig-master report` on a copy of a finished demo run
# (tests/data/demo_run, made by make_demo_fixture.sh) replays its 10 champions and their recovered
# individuals, and headless Chromium must play every champion without a console error, with the
# robot drawn at t = 2.5 s (check_report.py); a second report of the run must equal the first byte
# for byte. Usage: test_demo_report.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(realpath -m "${1:?usage: test_demo_report.sh BUILD_DIR}")
work=$(mktemp -d /tmp/evosig-demo-report.XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$here/../data/demo_run/." "$work/"
"$build/master/evosig-master" report "$work" 2> "$work/report.log" || { cat "$work/report.log"; exit 1; }
if grep -q "no 3-D replay" "$work/report.log"; then
  grep "no 3-D replay" "$work/report.log"
  echo "FAIL: a replay is missing from the demo's report"
  exit 1
fi
# The same results make the same page, byte for byte (figures included: matplotlib's SVG ids are salted).
mv "$work/report" "$work/first-report"
"$build/master/evosig-master" report "$work" 2> "$work/report.log" || { cat "$work/report.log"; exit 1; }
if ! diff -r "$work/first-report" "$work/report" > "$work/report.diff"; then
  head -20 "$work/report.diff"
  echo "FAIL: a second report of the same run differs from the first"
  exit 1
fi
echo "PASS: a second report of the same run is byte-identical ($(find "$work/report" -type f | wc -l) files)"
champions=$(($(wc -l < "$work/results/champions.csv") - 1))
/usr/bin/python3 "$here/check_report.py" "$work/report/index.html" "$work/screenshot.png" --players "$champions"
echo "PASS: the demo's report plays its $champions champions ($(du -h "$work/report/index.html" | cut -f1))"
