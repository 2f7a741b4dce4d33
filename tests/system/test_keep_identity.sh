#!/usr/bin/env bash
# signature.unchanged_mutants KEEP, the default, leaves today's result files byte-identical: the smoke
# experiment (2 local workers) and its statistics (`evosig-master report`) must give the digests in
# tests/data/smoke_results.sha256, made before issue 21, once the columns and tables it added (and
# declares in results/schema.json) are cut (tests/system/result_digest.py). Usage: test_keep_identity.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(realpath -m "${1:?usage: test_keep_identity.sh BUILD_DIR}")
work=$(mktemp -d /tmp/evosig-keep-identity.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$build/master/evosig-master" run --preset smoke --out "$work/run" --local-workers 2 --no-report > "$work/run.log" 2>&1 ||
  { cat "$work/run.log"; exit 1; }
grep -q "unchanged_mutants: UNCHANGED_MUTANTS_KEEP" "$work/run/config.textproto" ||
  { echo "FAIL: the smoke preset does not say KEEP"; exit 1; }
# The statistics are results too; the page itself (figures) is not compared.
"$build/master/evosig-master" report "$work/run" > "$work/report.log" 2>&1 || { cat "$work/report.log"; exit 1; }
/usr/bin/python3 "$here/result_digest.py" "$work/run/results" "$here/../data/smoke_results.sha256"
echo "PASS: KEEP gives the results made before issue 21, byte for byte outside the added columns and tables"
