#!/usr/bin/env bash
# The paper-width dress rehearsal (docs/deployment.md, "Paper-width rehearsal"): the real master runs
# a config (default bench/scale/rehearsal.textproto: the paper at full width with the generations cut)
# with surrogate workers on this machine, and this script measures what a paper-scale run needs:
#
#   - the master's RSS every SAMPLE seconds (RUN_DIR.rehearsal/rss.csv) and its peak;
#   - one interruption (SIGTERM at INTERRUPT_AT of the planned evaluations): checkpoint size and the
#     durable write time (master.log), and how long `resume` takes from it;
#   - the results' size per file, and rows per file;
#   - `report`: its statistics' and page's time and peak memory, the page's size, and whether it
#     opens in headless Chromium (tests/browser/check_report.py) within a minute;
#   - `plan --run` on the finished run (its disk, memory and checkpoint predictions).
#
#   bench/scale/run_rehearsal.sh BUILD_DIR RUN_DIR [CONFIG]
#
# Environment: WORKERS (local surrogate workers, 2), SAMPLE (seconds between RSS samples, 60),
# INTERRUPT_AT (share of the planned evaluations, 0.5; 0 = never), NICE (10), CHECK=1 (the CI's narrow
# version: also an uninterrupted run of the same config, whose results/ (parts too) must be byte-identical to the
# interrupted one's, and RSS_BOUND_MIB, default 400, on the master's peak RSS), BROWSER=0 (skip Chromium).
# Prints a summary (also RUN_DIR.rehearsal/summary.txt); exit 1 when a check fails.
set -euo pipefail
BUILD=$(cd "$1" && pwd)
RUN=$2
HERE=$(cd "$(dirname "$0")" && pwd)
CONFIG=${3:-$HERE/rehearsal.textproto}
M=$BUILD/master/evosig-master
WORKERS=${WORKERS:-2}
SAMPLE=${SAMPLE:-60}
INTERRUPT_AT=${INTERRUPT_AT:-0.5}
NICE=${NICE:-10}
CHECK=${CHECK:-0}
BROWSER=${BROWSER:-1}
RSS_BOUND_MIB=${RSS_BOUND_MIB:-400}
OUT=$RUN.rehearsal
rm -rf "$RUN" "$OUT"
mkdir -p "$OUT"
SUMMARY=$OUT/summary.txt
: > "$SUMMARY"
say() { echo "$*" | tee -a "$SUMMARY"; }
fail() { say "FAIL: $*"; exit 1; }
now() { date +%s.%N; }

# Samples the master's RSS (KiB) and evaluations done until it exits: t,rss_kib,evaluations_done.
sample_rss() {
  local pid=$1 t0=$2 file=$OUT/rss.csv
  [ -s "$file" ] || echo "seconds,rss_kib,evaluations_done" > "$file"
  while kill -0 "$pid" 2>/dev/null; do
    local rss done
    rss=$(awk '/^VmRSS:/ {print $2}' /proc/"$pid"/status 2>/dev/null || true)
    done=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["evaluations"].get("done", 0))' \
           "$RUN/status.json" 2>/dev/null || echo "")
    [ -n "$rss" ] && echo "$(awk -v a="$(now)" -v b="$t0" 'BEGIN {printf "%.0f", a - b}'),$rss,$done" >> "$file"
    sleep "$SAMPLE"
  done
}

planned() {
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["evaluations"].get("planned", 0))' \
    "$RUN/status.json" 2>/dev/null || echo 0
}
done_now() {
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["evaluations"].get("done", 0))' \
    "$RUN/status.json" 2>/dev/null || echo 0
}

T0=$(now)
say "rehearsal: $CONFIG -> $RUN ($WORKERS surrogate workers, nice $NICE, RSS every $SAMPLE s)"
nice -n "$NICE" "$M" run --config "$CONFIG" --surrogate --out "$RUN" --local-workers "$WORKERS" --no-report \
  > "$OUT/master-run.out" 2>&1 &
MASTER=$!
sample_rss "$MASTER" "$T0" &
SAMPLER=$!
interrupted=0
if [ "$INTERRUPT_AT" != 0 ]; then
  while kill -0 "$MASTER" 2>/dev/null; do
    p=$(planned); d=$(done_now)
    if [ "$p" -gt 0 ] && awk -v d="$d" -v p="$p" -v f="$INTERRUPT_AT" 'BEGIN {exit !(d >= f * p)}'; then
      kill -TERM "$MASTER"; interrupted=1; break
    fi
    sleep 1
  done
fi
wait "$MASTER" || fail "the master exited with $?"
wait "$SAMPLER" || true
if [ "$interrupted" = 1 ]; then
  CKPT=$(ls -t "$RUN"/checkpoint/ckpt-*.pb | head -1)
  say "interrupted at $(done_now) of $(planned) evaluations; newest checkpoint $(basename "$CKPT"): $(stat -c %s "$CKPT") bytes"
  grep -h "written durably" "$RUN/log/master.log" | tail -3 | sed 's/^/  /' | tee -a "$SUMMARY"
  T1=$(now)
  nice -n "$NICE" "$M" resume "$RUN" --local-workers "$WORKERS" --no-report > "$OUT/master-resume.out" 2>&1 &
  MASTER=$!
  sample_rss "$MASTER" "$T0" &
  SAMPLER=$!
  wait "$MASTER" || fail "the resumed master exited with $?"
  wait "$SAMPLER" || true
  say "resume: $(grep -h 'jobs restored in' "$RUN/log/master.log" | tail -1 | sed 's/.*checkpoint/checkpoint/')"
  say "resumed session: $(awk -v a="$(now)" -v b="$T1" 'BEGIN {printf "%.0f", a - b}') s"
fi
WALL=$(awk -v a="$(now)" -v b="$T0" 'BEGIN {printf "%.0f", a - b}')
grep -q RUN_STATE_FINISHED "$RUN/status.json" || fail "the run did not finish"
# What the run itself wrote (before `report` adds its statistics beside it), to compare with a reference.
result_sums() { (cd "$1/results" && find . -type f | LC_ALL=C sort | xargs sha256sum); }
result_sums "$RUN" > "$OUT/results.sha256"
PEAK_KIB=$(awk -F, 'NR > 1 && $2 > m {m = $2} END {print m + 0}' "$OUT/rss.csv")
say "finished in $WALL s; $(grep -h 'all stages finished' "$RUN/log/master.log" | tail -1 | sed 's/.*all stages/all stages/')"
say "master RSS: peak $((PEAK_KIB / 1024)) MiB sampled ($(grep -h master_peak_rss_bytes "$RUN/usage.textproto" | awk '{printf "%d MiB by the kernel (last incarnation)", $2 / 1048576}'))"
say "results (bytes, rows incl. header):"
for f in "$RUN"/results/*.csv; do
  printf '  %-28s %12d %10d\n' "$(basename "$f")" "$(stat -c %s "$f")" "$(wc -l < "$f")" | tee -a "$SUMMARY"
done
say "  results/ total $(du -sb "$RUN/results" | cut -f1) bytes (parts/ $(du -sb "$RUN/results/parts" | cut -f1))"

# The report, timed, with its peak memory (GNU time: the largest of the process tree).
/usr/bin/time -v "$M" report "$RUN" > "$OUT/report.out" 2> "$OUT/report.time" || { cat "$OUT/report.out"; fail "report failed"; }
PAGE=$RUN/report/index.html
[ -s "$PAGE" ] || fail "no report page"
grep -q "<title>SURROGATE" "$PAGE" || fail "the report of a surrogate run does not say SURROGATE in its title"
say "report: $(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$OUT/report.time") wall, peak RSS $(awk -F': ' '/Maximum resident/ {printf "%d MiB", $2 / 1024}' "$OUT/report.time"); page $(stat -c %s "$PAGE") bytes"
grep -h "report: statistics in\|report: wrote\|replays traced" "$OUT/report.out" "$RUN/log/master.log" 2>/dev/null | sed 's/^.*report:/  report:/' | tee -a "$SUMMARY" || true
if [ "$BROWSER" = 1 ]; then
  B0=$(now)
  if /usr/bin/python3 "$HERE/../../tests/browser/check_report.py" "$PAGE" "$OUT/shot.png" > "$OUT/browser.out" 2>&1; then
    say "headless Chromium: opened and played in $(awk -v a="$(now)" -v b="$B0" 'BEGIN {printf "%.1f", a - b}') s ($(tail -1 "$OUT/browser.out"))"
  else
    say "headless Chromium: FAILED after $(awk -v a="$(now)" -v b="$B0" 'BEGIN {printf "%.1f", a - b}') s: $(tail -3 "$OUT/browser.out" | tr '\n' ' ')"
    [ "$CHECK" = 1 ] && fail "the report does not open in headless Chromium"
  fi
fi

# plan --run: its predictions of disk, checkpoint and memory against what the run measured.
"$M" plan --config "$CONFIG" --run "$RUN" --calibrate 2 > "$OUT/plan.txt" 2>&1 || fail "plan failed"
say "plan --run (predictions):"
grep -i "disk\|checkpoint\|memory\|results" "$OUT/plan.txt" | sed 's/^/  /' | tee -a "$SUMMARY"

if [ "$CHECK" = 1 ]; then
  [ "$((PEAK_KIB / 1024))" -le "$RSS_BOUND_MIB" ] || fail "the master's peak RSS $((PEAK_KIB / 1024)) MiB exceeds $RSS_BOUND_MIB MiB"
  REF=$RUN.reference
  rm -rf "$REF"
  nice -n "$NICE" "$M" run --config "$CONFIG" --surrogate --out "$REF" --local-workers "$WORKERS" --no-report \
    > "$OUT/master-reference.out" 2>&1 || fail "the uninterrupted reference run failed"
  result_sums "$REF" > "$OUT/reference.sha256"
  diff "$OUT/reference.sha256" "$OUT/results.sha256" > "$OUT/results.diff" ||
    fail "the interrupted and resumed run's results differ from an uninterrupted run's (see $OUT/results.diff)"
  say "check: $(wc -l < "$OUT/results.sha256") result files compared"
  say "check: results/ of the interrupted run byte-identical to an uninterrupted run's; peak RSS within $RSS_BOUND_MIB MiB; report made"
fi
say "summary: $SUMMARY"
