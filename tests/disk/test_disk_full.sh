#!/usr/bin/env bash
# A full disk (docs/deployment.md, "A full disk"): the run directory on a size-limited tmpfs that this
# test mounts (and always unmounts) fills up in the middle of the smoke experiment.
#   - the master stops with one clear error naming the file and the space it needed, and the newest
#     valid checkpoint; no temporary file is left; every finished result file is intact (each champion
#     and recovery file equals the reference's, each part file is a prefix of the reference's);
#   - after space is freed, `resume` finishes with results/ byte-identical to an uninterrupted run;
#   - the same for a worker's trace (`evosig-worker eval --trace`): one clear error, no file left,
#     and the same command writes the identical trace once there is space.
# Needs root (mount). Usage: tests/disk/test_disk_full.sh BUILD_DIR
set -euo pipefail
BUILD=$(cd "$1" && pwd)
M=$BUILD/master/evosig-master
W=$BUILD/worker/evosig-worker
TMP=$(mktemp -d /tmp/evosig-diskfull.XXXXXX)
MNT=$TMP/mnt
mkdir -p "$MNT"
cleanup() {
  for _ in 1 2 3 4 5; do mountpoint -q "$MNT" || break; umount "$MNT" 2>/dev/null || { sleep 1; umount -l "$MNT" 2>/dev/null || true; }; done
  rm -rf "$TMP"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The reference: the smoke experiment on an ordinary disk, uninterrupted.
"$M" run --preset smoke --out "$TMP/ref" --local-workers 2 --no-report > "$TMP/ref.out" 2>&1 || fail "reference run"
USED_KIB=$(du -sk "$TMP/ref" | cut -f1)
echo "reference run directory: $USED_KIB KiB"

# A tmpfs with room for about half of it: the run fills it in the middle.
mount -t tmpfs -o size=$((USED_KIB * 4))k tmpfs "$MNT"
FREE_KIB=$((USED_KIB / 2))
fallocate -l $(( (USED_KIB * 4 - FREE_KIB) * 1024 )) "$MNT/filler" 2>/dev/null ||
  dd if=/dev/zero of="$MNT/filler" bs=1024 count=$((USED_KIB * 4 - FREE_KIB)) status=none
echo "tmpfs: $(df -k --output=avail "$MNT" | tail -1) KiB free"
set +e
"$M" run --preset smoke --out "$MNT/run" --local-workers 2 --no-report > "$TMP/full.out" 2>&1
code=$?
set -e
[ "$code" = 1 ] || { cat "$TMP/full.out"; fail "the master exited $code on a full disk, not 1"; }
grep -c "no space left on the device" "$TMP/full.out" | grep -qx 1 || { cat "$TMP/full.out"; fail "not exactly one disk-full error"; }
ERR=$(grep "no space left on the device" "$TMP/full.out")
echo "master: $ERR"
echo "$ERR" | grep -q "cannot write $MNT/run/" || fail "the error does not name the file"
echo "$ERR" | grep -Eq "it needs [0-9]+ bytes; [0-9]+ bytes are free there" || fail "the error does not give the space needed"
echo "$ERR" | grep -q "the newest valid checkpoint is $MNT/run/checkpoint/ckpt-" || fail "the error does not name the checkpoint"
echo "$ERR" | grep -q "evosig-master resume $MNT/run" || fail "the error does not say how to continue"
[ -z "$(find "$MNT/run" -name '*.tmp')" ] || fail "temporary files left: $(find "$MNT/run" -name '*.tmp')"
NEWEST=$(echo "$ERR" | sed 's/.*the newest valid checkpoint is \([^ ]*\) and.*/\1/')
[ -f "$NEWEST" ] || fail "the named checkpoint $NEWEST does not exist"
[ "$(ls "$MNT/run/checkpoint" | tail -1)" = "$(basename "$NEWEST")" ] || fail "a newer checkpoint file than the one named"
# Finished files are intact: whole champion/recovery files equal the reference's, part files are prefixes.
finished=0
for f in $(cd "$MNT/run/results" && find champions recovery -type f 2>/dev/null); do
  cmp -s "$MNT/run/results/$f" "$TMP/ref/results/$f" || fail "$f differs from the reference"
  finished=$((finished + 1))
done
for f in "$MNT/run/results/parts/"*.csv; do
  n=$(stat -c %s "$f")
  cmp -s -n "$n" "$f" "$TMP/ref/results/parts/$(basename "$f")" || fail "part file $(basename "$f") is not a prefix of the reference's"
done
[ ! -f "$MNT/run/results/evolution.csv" ] || echo "(the final tables had been written)"
echo "intact: $finished finished champion/recovery files, $(ls "$MNT/run/results/parts" | wc -l) part files"

# Space again: resume finishes, byte-identical.
rm "$MNT/filler"
"$M" resume "$MNT/run" --local-workers 2 --no-report > "$TMP/resume.out" 2>&1 || { cat "$TMP/resume.out"; fail "resume after freeing space"; }
diff -r "$TMP/ref/results" "$MNT/run/results" > "$TMP/results.diff" || { head -20 "$TMP/results.diff"; fail "resumed results differ"; }
echo "resumed after freeing space: results/ byte-identical to the uninterrupted run"

# A worker's trace.
"$W" eval --random-genome --encoding supg --seed 3 --trace "$TMP/ref.trace.csv" > "$TMP/ref.eval.json"
TRACE_KIB=$(du -k "$TMP/ref.trace.csv" | cut -f1)
AVAIL=$(df -k --output=avail "$MNT" | tail -1)
fallocate -l $(( (AVAIL - TRACE_KIB / 2) * 1024 )) "$MNT/filler" 2>/dev/null ||
  dd if=/dev/zero of="$MNT/filler" bs=1024 count=$((AVAIL - TRACE_KIB / 2)) status=none
set +e
"$W" eval --random-genome --encoding supg --seed 3 --trace "$MNT/trace.csv" > "$TMP/full.eval.json" 2> "$TMP/full.eval.err"
code=$?
set -e
[ "$code" = 1 ] || { cat "$TMP/full.eval.err"; fail "the worker exited $code on a full disk, not 1"; }
grep -c "no space left on the device" "$TMP/full.eval.err" | grep -qx 1 || { cat "$TMP/full.eval.err"; fail "not one clear error"; }
grep -Eq "cannot write $MNT/trace.csv \(it needs [0-9]+ bytes" "$TMP/full.eval.err" || { cat "$TMP/full.eval.err"; fail "the error does not name the trace and its size"; }
[ ! -e "$MNT/trace.csv" ] && [ ! -e "$MNT/trace.csv.tmp" ] || fail "a cut trace was left behind"
echo "worker: $(grep 'no space' "$TMP/full.eval.err")"
rm "$MNT/filler"
"$W" eval --random-genome --encoding supg --seed 3 --trace "$MNT/trace.csv" > "$TMP/again.eval.json"
cmp "$TMP/ref.trace.csv" "$MNT/trace.csv" || fail "the trace written after freeing space differs"
cmp "$TMP/ref.eval.json" "$TMP/again.eval.json" || fail "the result differs"
echo "PASS"
