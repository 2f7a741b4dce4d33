#!/usr/bin/env bash
# The evolution oracle: the authors' full SUPG program (hexa_supg_hyperneat, sferes2-2014 NSGA-II,
# built by build_original_programs.sh with nb_gen = 200) and evosig on the same experiment, R
# replicates each, population 100, 200 generations, everything in OUT (outside the repository).
#
#   bench/original/evolution_oracle.sh [--work /tmp/evosig-original] [--build build] [--out /work/oracle-runs]
#       [--replicates 5] [--parallel 1] [--program supg|cpgfb|cpgfb-duty05|cpgfb-paper] [--population 100] [original|evosig|both]
#
# --program cpgfb runs GECCO16's hexa_coupledcpgwithfb_hyperneat (ONLY=cpgfb build_original_programs.sh)
# and evosig's ENCODING_CPG_FB, in OUT/original-cpgfb and OUT/evosig-cpgfb. --population N (not 100)
# changes both sides: evosig's config, and the authors' program built with ORIGINAL_CPGFB_POP=N
# (bin/hexa_coupledcpgwithfb_hyperneat_popN, Params::pop::size patched); the runs go to
# OUT/original-cpgfb-popN and OUT/evosig-cpgfb-popN. SUPG runs at the authors' 100 only.
# --program cpgfb-duty05 runs that program without its duty-factor output (ORIGINAL_CPGFB_FIXED_DUTY=1
# build_original_programs.sh: two CPPN outputs, duty factor 0.5, as in the paper and evosig) into
# OUT/original-cpgfb-duty05[-popN]; --program cpgfb-paper also without nn2-DT's CONSTRAINED_SUPG
# (ORIGINAL_CPGFB_UNCONSTRAINED=1 too: nn2-2014's CPPN mutations), into OUT/original-cpgfb-paper[-popN].
# The evosig side of both is --program cpgfb's (the same config, the same runs).
#
# Resumable: a finished replicate has OUT/SIDE/repNN/DONE and is skipped. sferes2-2014 cannot resume a
# run (its dumps hold only the Pareto front, no population or random state), so an unfinished original
# replicate starts again from scratch (a fresh seed: sferes2 seeds srand with time(0) + pid and prints
# it to its log); an unfinished evosig replicate is resumed from its newest checkpoint
# (`evosig-master resume`), bit-identical to an uninterrupted run.
#
# evosig side: one run per replicate (seed = replicate number), config below: preset paper, SUPG only,
# 200 generations, signature and recovery off, a checkpoint every 50 generations kept (the compare
# script reads the population's CPPN sizes from them). Everything runs under nice -n 15.
# Compare: /usr/bin/python3 bench/original/evolution_compare.py --out OUT
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
WORK=${EVOSIG_ORIGINAL_WORK:-/tmp/evosig-original}
BUILD=build
OUT=/work/oracle-runs
R=5
P=1
SIDE=both
PROGRAM=supg
POP=100
while [ $# -gt 0 ]; do
  case "$1" in
    --work) WORK=$2; shift 2 ;;
    --build) BUILD=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --replicates) R=$2; shift 2 ;;
    --parallel) P=$2; shift 2 ;;
    --program) PROGRAM=$2; shift 2 ;;
    --population) POP=$2; shift 2 ;;
    original|evosig|both) SIDE=$1; shift ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
case "$(cd "$(dirname "$OUT")" && pwd)/" in "$(cd "$HERE/../.." && pwd)/"*) echo "OUT must be outside the repository" >&2; exit 2 ;; esac
WORK=$(cd "$WORK" && pwd)
BUILD=$(cd "$BUILD" && pwd)
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
case $PROGRAM in
  supg) ORIGINAL=$WORK/bin/hexa_supg_hyperneat; ENCODING=ENCODING_SUPG; SUFFIX="" ;;
  cpgfb) ORIGINAL=$WORK/bin/hexa_coupledcpgwithfb_hyperneat; ENCODING=ENCODING_CPG_FB; SUFFIX=-cpgfb ;;
  cpgfb-duty05) ORIGINAL=$WORK/bin/hexa_coupledcpgwithfb_hyperneat_duty05; ENCODING=ENCODING_CPG_FB; SUFFIX=-cpgfb ;;
  cpgfb-paper) ORIGINAL=$WORK/bin/hexa_coupledcpgwithfb_hyperneat_duty05_nn2014; ENCODING=ENCODING_CPG_FB; SUFFIX=-cpgfb ;;
  *) echo "unknown program $PROGRAM" >&2; exit 2 ;;
esac
if [ "$POP" != 100 ]; then
  [ "$PROGRAM" != supg ] || { echo "--population: SUPG runs at the authors' 100 only" >&2; exit 2; }
  ORIGINAL=${ORIGINAL}_pop$POP
  SUFFIX=$SUFFIX-pop$POP
fi
ORIGINAL_SUFFIX=$SUFFIX  # the evosig side of cpgfb-duty05 and cpgfb-paper is cpgfb's; only the authors' differs
EVOSIG_PROGRAM=$PROGRAM  # the runs' name too, so that cpgfb-paper's evosig side is cpgfb's run for run
case $PROGRAM in cpgfb-*) ORIGINAL_SUFFIX=${SUFFIX/-cpgfb/-$PROGRAM}; EVOSIG_PROGRAM=cpgfb ;; esac
[ -x "$ORIGINAL" ] || [ "$SIDE" = evosig ] || { echo "no $ORIGINAL (bench/original/build_original_programs.sh)" >&2; exit 2; }
MASTER=$BUILD/master/evosig-master

run_original() {  # $1 = replicate number
  local dir; dir=$(printf '%s/original%s/rep%02d' "$OUT" "$ORIGINAL_SUFFIX" "$1")
  [ -f "$dir/DONE" ] && return 0
  rm -rf "$dir"; mkdir -p "$dir"
  cp "$WORK/src/PATCHES.txt" "$dir/"
  # build_original_programs.sh writes each CPG-f/b binary's patch list beside it
  [ "$PROGRAM" = supg ] || cp "$ORIGINAL.PATCHES.txt" "$dir/PATCHES-cpgfb.txt" || echo "no patch list: rebuild $ORIGINAL" >&2
  (cd "$dir" && nice -n 15 "$ORIGINAL" > log.txt 2>&1) && touch "$dir/DONE"
}

run_evosig() {
  local dir; dir=$(printf '%s/evosig%s/rep%02d' "$OUT" "$SUFFIX" "$1")
  [ -f "$dir/DONE" ] && return 0
  mkdir -p "$dir"
  if [ -f "$dir/run/config.textproto" ]; then
    nice -n 15 "$MASTER" resume "$dir/run" --local-workers 1 --no-report >> "$dir/log.txt" 2>&1
  else
    cat > "$dir/experiment.textproto" <<EOF
preset: "paper"
name: "oracle-$EVOSIG_PROGRAM-r$1"
seed: $1
encodings: $ENCODING
replicates: 1
evolution { population_size: $POP generations: 200 }
signature { enabled: false }
recovery { enabled: false }
checkpoint { interval_seconds: 1000000 interval_batches: 50 keep: 100 }
EOF
    nice -n 15 "$MASTER" run --config "$dir/experiment.textproto" --out "$dir/run" --local-workers 1 --no-report > "$dir/log.txt" 2>&1
  fi
  # A master stopped by a signal exits 0 after its checkpoint: finished only once the merged table is there.
  [ -s "$dir/run/results/evolution.csv" ] && touch "$dir/DONE"
}

export -f run_original run_evosig
export OUT WORK ORIGINAL MASTER PROGRAM EVOSIG_PROGRAM ENCODING SUFFIX ORIGINAL_SUFFIX POP
jobs=()
for r in $(seq 1 "$R"); do
  case $SIDE in
    original) jobs+=("run_original $r") ;;
    evosig) jobs+=("run_evosig $r") ;;
    both) jobs+=("run_original $r" "run_evosig $r") ;;
  esac
done
printf '%s\n' "${jobs[@]}" | xargs -P "$P" -I{} bash -c '{}'
echo "oracle runs in $OUT:"
ls -d "$OUT"/*/rep*/DONE 2>/dev/null || true
