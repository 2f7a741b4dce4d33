#!/usr/bin/env bash
# Builds the authors' SUPG evaluation (Tarapore & Mouret 2015, exp/hexa_supg_hyperneat) from public
# snapshots, with the minimal patches listed below, plus bench/original/original_driver.cpp linked
# against it. Nothing of the authors' code lives in this repository: it is extracted here from git.
#
#   bench/original/build_original.sh [--work DIR] [--robdyn-sferes GITDIR] [--robdyn GITDIR] [--nn2 GITDIR]
#
# Repositories: a local git dir (bare or not) per repository, from a flag or an environment variable
# (ROBDYN_SFERES_GIT, ROBDYN_GIT, NN2_GIT); when neither is given, the public repository is cloned
# (bare) into the work dir. Work dir: --work or EVOSIG_ORIGINAL_WORK, default /tmp/evosig-original.
#
# Output (in the work dir):
#   bin/original-driver                 fidelity build, servo unmodified (stale AMotor angle)
#   bin/original-driver-current-angle   fidelity build, servo reads the current hinge angle (one line)
#   bin/original-driver-release         the authors' release flags, servo unmodified (for timing)
#   bin/original-driver-release-current-angle
#   (VARIANTS="fidelity ..." builds only those; VARIANTS=none only extracts and patches)
#   src/                                the extracted and patched sources; src/PATCHES.txt lists the patches
#
# Requires (Debian 12): g++, libode-dev (0.16, double precision), libeigen3-dev, libboost-dev.
set -euo pipefail

# ---- exact commits -------------------------------------------------------------------------------
ROBDYN_SFERES_URL=https://github.com/daneshtarapore/robdyn-sferes
ROBDYN_SFERES_COMMIT=a89a0f50ba655232aa9f313fbac654f7d89d911e  # HEAD: exp/hexa_supg_hyperneat + vendored sferes2 (2014)
ROBDYN_URL=https://github.com/resibots/robdyn
ROBDYN_COMMIT=0f12d1651660dbc98c8205a9fcc84cc81489f3bb         # the robdyn submodule of robdyn-sferes@a89a0f5
ROBDYN_PAPER_ERA_COMMIT=ec3ca6b076f635488b623d6cfce54cc476a46c14 # 2014 import: source of the contact values
NN2_URL=https://github.com/sferes2/nn2
NN2_COMMIT=72f42911827210dd91f0c075ff46c8491ff0faef            # the nn2 submodule of robdyn-sferes@a89a0f5

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
WORK=${EVOSIG_ORIGINAL_WORK:-/tmp/evosig-original}
RS_GIT=${ROBDYN_SFERES_GIT:-}
RD_GIT=${ROBDYN_GIT:-}
NN_GIT=${NN2_GIT:-}
CXX=${CXX:-g++}
while [ $# -gt 0 ]; do
  case "$1" in
    --work) WORK=$2; shift 2 ;;
    --robdyn-sferes) RS_GIT=$2; shift 2 ;;
    --robdyn) RD_GIT=$2; shift 2 ;;
    --nn2) NN_GIT=$2; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
case "$WORK" in "$(cd "$HERE/../.." && pwd)"*) echo "the work dir must be outside the repository" >&2; exit 2 ;; esac
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)

gitdir_of() {  # $1 = given dir or "", $2 = URL, $3 = name -> prints a git dir holding the commits
  local given=$1 url=$2 name=$3
  if [ -n "$given" ]; then
    if [ -d "$given/.git" ]; then echo "$given/.git"; else echo "$given"; fi
  else
    [ -d "$WORK/git/$name.git" ] || git clone --bare --quiet "$url" "$WORK/git/$name.git" >&2
    echo "$WORK/git/$name.git"
  fi
}
RS_GIT=$(gitdir_of "$RS_GIT" "$ROBDYN_SFERES_URL" robdyn-sferes)
RD_GIT=$(gitdir_of "$RD_GIT" "$ROBDYN_URL" robdyn)
NN_GIT=$(gitdir_of "$NN_GIT" "$NN2_URL" nn2)

# ---- extract the exact commits -------------------------------------------------------------------
SRC=$WORK/src
rm -rf "$SRC"
mkdir -p "$SRC/robdyn" "$SRC/rs"
git --git-dir="$RS_GIT" archive "$ROBDYN_SFERES_COMMIT" sferes2 exp/hexa_supg_hyperneat | tar -x -C "$SRC/rs"
mv "$SRC/rs/sferes2" "$SRC/sferes2"
mkdir -p "$SRC/sferes2/exp" "$SRC/sferes2/modules/nn2"
rm -f "$SRC/sferes2/exp/"hexa_*                              # symlinks to ../../exp/* in the snapshot
mv "$SRC/rs/exp/hexa_supg_hyperneat" "$SRC/sferes2/exp/"     # the layout of a sferes2 checkout
rm -rf "$SRC/rs"
git --git-dir="$NN_GIT" archive "$NN2_COMMIT" | tar -x -C "$SRC/sferes2/modules/nn2"
git --git-dir="$RD_GIT" archive "$ROBDYN_COMMIT" src | tar -x -C "$SRC/robdyn"
EXP=$SRC/sferes2/exp/hexa_supg_hyperneat
# Check that the commits pinned by robdyn-sferes are the ones we build.
for sub in robdyn:$ROBDYN_COMMIT modules/nn2:$NN2_COMMIT; do
  pinned=$(git --git-dir="$RS_GIT" ls-tree "$ROBDYN_SFERES_COMMIT" "${sub%%:*}" | awk '{print $3}')
  [ "$pinned" = "${sub#*:}" ] || { echo "robdyn-sferes pins ${sub%%:*} at $pinned, not ${sub#*:}" >&2; exit 1; }
done

# ---- minimal patches (each: file, what, why) -----------------------------------------------------
PATCHES=$SRC/PATCHES.txt
: > "$PATCHES"
patch_sed() {  # $1 = file, $2 = sed expression, $3 = reason; fails if the file does not change
  local file=$1 expr=$2 why=$3 before
  before=$(md5sum < "$file")
  sed -i -e "$expr" "$file"
  [ "$(md5sum < "$file")" != "$before" ] || { echo "patch did not apply: $file: $expr" >&2; exit 1; }
  printf '%s: %s  -- %s\n' "${file#$SRC/}" "$expr" "$why" >> "$PATCHES"
}

# 1. Contact parameters: robdyn 0f12d16 carries the 2015-09-22 "tuning" (7aa6513: mu 0.9, slip 0.02);
#    the paper-era values are those of robdyn ec3ca6b (2014) src/ode/environment_hexa.cc:
#    mu = 0.8, slip1 = slip2 = 0.01; soft_erp = 0.1 and soft_cfm = 0.001 are the same in both commits.
ENVH=$SRC/robdyn/src/ode/environment_hexa.cc
git --git-dir="$RD_GIT" show "$ROBDYN_PAPER_ERA_COMMIT:src/ode/environment_hexa.cc" | grep -q 'surface.mu = 0.8;' \
  || { echo "robdyn $ROBDYN_PAPER_ERA_COMMIT does not have mu = 0.8" >&2; exit 1; }
patch_sed "$ENVH" 's|contact\[i\]\.surface\.mu = 0\.9;|contact[i].surface.mu = 0.8;|' \
  "paper-era friction (robdyn ec3ca6b environment_hexa.cc: mu = 0.8)"
patch_sed "$ENVH" 's|surface\.slip1 = 0\.02;|surface.slip1 = 0.01;|; s|surface\.slip2 = 0\.02;|surface.slip2 = 0.01;|' \
  "paper-era slip (robdyn ec3ca6b environment_hexa.cc: slip1 = slip2 = 0.01)"
grep -q 'soft_erp = 0.1;' "$ENVH" && grep -q 'soft_cfm = 0.001;' "$ENVH" \
  || { echo "unexpected soft_erp/soft_cfm in $ENVH" >&2; exit 1; }
echo "robdyn/src/ode/environment_hexa.cc: soft_erp = 0.1, soft_cfm = 0.001 unchanged (same in ec3ca6b and 0f12d16)" >> "$PATCHES"

# 2. ODE >= 0.14 asserts (and aborts: "Bad argument(s) in setAxisValue()") when the third axis of an
#    Euler-mode AMotor is given relative to body 1, which ServoDynamixel::set_axis does; ODE 0.13 (the
#    paper's era) accepted it, stored rel = 1 and the body-1 axis, and recomputed the Euler reference
#    vectors. Switching the AMotor to User mode for that one call and back to Euler leaves exactly
#    the state ODE 0.13 left (same rel, same stored axis, references recomputed by setOperationMode).
SDH=$SRC/robdyn/src/ode/servodynamixel.hh
patch_sed "$SDH" 's|dJointSetAMotorAxis(_amotor, 2, 1, \(.*\));|{ dJointSetAMotorMode(_amotor, dAMotorUser); dJointSetAMotorAxis(_amotor, 2, 1, \1); dJointSetAMotorMode(_amotor, dAMotorEuler); }|' \
  "ODE 0.16 asserts on an Euler AMotor's axis 2 relative to body 1; User mode around the call gives ODE 0.13's joint state"

# 3. Boost >= 1.65 removed boost/tr1; the header is included but nothing of tr1 is used.
patch_sed "$EXP/gen_hnn.hpp" 's|#include <boost/tr1/tuple.hpp>|#include <boost/tuple/tuple.hpp>|' \
  "boost/tr1 no longer exists (Boost 1.74)"

# 4. Two-phase lookup (GCC >= 4.7 enforces it): a member template of a dependent type needs 'template'.
patch_sed "$EXP/simu.hpp" 's|substrate()\[0\]\[n\]\.get<|substrate()[0][n].template get<|g' \
  "dependent member template: _ctrlrob.substrate()[0][n].template get<k>() (C++ two-phase lookup)"

# 5. The experiment's Params, globals and init_simu live in hexa_supg_hyperneat.cpp together with main()
#    and the TBB/MPI/NSGA-II machinery. The driver needs only those three, so they are cut out verbatim
#    (from "struct Params" up to, not including, "SFERES_FITNESS(FitSpace") into a header.
sed -n '/^struct Params$/,/^SFERES_FITNESS(FitSpace/p' "$EXP/hexa_supg_hyperneat.cpp" | sed '$d' > "$EXP/params_globals_init_simu.hpp"
grep -q '^void init_simu' "$EXP/params_globals_init_simu.hpp" || { echo "init_simu not found" >&2; exit 1; }
echo "exp/hexa_supg_hyperneat/params_globals_init_simu.hpp: verbatim lines 'struct Params' .. before 'SFERES_FITNESS(FitSpace' of hexa_supg_hyperneat.cpp -- Params, namespace global and init_simu without main/TBB/MPI" >> "$PATCHES"

# 6. Variant tree: the MX-28 servo reads the current hinge angle instead of the Euler AMotor angle,
#    which ODE computes only inside dWorldStep (getInfo1), i.e. the angle at the start of the previous
#    step. One line of src/ode/servodynamixel.hh; everything else identical.
rm -rf "$SRC/robdyn-current-angle"
cp -a "$SRC/robdyn" "$SRC/robdyn-current-angle"
SD=$SRC/robdyn-current-angle/src/ode/servodynamixel.hh
before=$(md5sum < "$SD")
sed -i 's|float pos = dJointGetAMotorAngle(_amotor, i);|float pos = dJointGetHingeAngle(_ball); // evosig bench: current angle|' "$SD"
[ "$(md5sum < "$SD")" != "$before" ] || { echo "current-angle patch did not apply" >&2; exit 1; }
echo "robdyn-current-angle/src/ode/servodynamixel.hh: _asserv reads dJointGetHingeAngle(_ball) instead of dJointGetAMotorAngle(_amotor, 0)  -- variant only: the current angle" >> "$PATCHES"

# Not built: robdyn's own robot/*.cc (robdyn's robot::Hexapod would clash with the experiment's own
# hexapod.cc, as it does not in the authors' build where the experiment's library comes first), the
# OSG renderer, sferes2's TBB/MPI evaluators, NSGA-II and main().

# ---- compile -------------------------------------------------------------------------------------
ODE_CFLAGS=$(pkg-config --cflags ode 2>/dev/null || true)
ODE_LIBS=$(pkg-config --libs ode 2>/dev/null || echo -lode)
grep -q '#define dDOUBLE' /usr/include/ode/precision.h || { echo "ODE is not double precision" >&2; exit 1; }
EIGEN=-I/usr/include/eigen3
COMMON_DEFS="-DNO_OSG -DNO_MPI -DNO_PARALLEL -DEIGEN3_ENABLED -DNDEBUG"
WARN="-w"
# Fidelity build: IEEE semantics (no fast-math), like evosig's -ffp-contract=off build.
FID_ROBDYN="-std=c++14 -O2 -ffp-contract=off $COMMON_DEFS"
FID_EXP="-std=c++14 -O2 -ffp-contract=off $COMMON_DEFS"
# Release build, the authors' flags: robdyn's wscript (release) and sferes2's wscript (release).
REL_ROBDYN="-std=c++14 -D_REENTRANT -fPIC -ftemplate-depth-128 -DNO_OSG -DNDEBUG -O3 -fomit-frame-pointer -finline-functions -ftracer -funroll-loops -fstrict-aliasing -ffast-math -mfpmath=sse -march=core2 -msse2"
REL_EXP="-std=c++14 -pthread $COMMON_DEFS -O3 -ffast-math"

mkdir -p "$WORK/bin" "$WORK/obj"
JOBS=${JOBS:-2}
FAILED=0
run_job() {  # runs "$@" in the background, at most $JOBS at a time
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || FAILED=1; done
  "$@" &
}
wait_all() {
  while [ -n "$(jobs -rp)" ]; do wait -n || FAILED=1; done
  wait || FAILED=1
  [ $FAILED = 0 ] || { echo "compilation failed" >&2; exit 1; }
}
build_variant() {  # $1 = name suffix, $2 = robdyn tree, $3 = robdyn flags, $4 = experiment flags
  local name=$1 rd=$2 rflags=$3 eflags=$4 obj=$WORK/obj/variant$1 objs=()
  mkdir -p "$obj"
  local inc="-I$rd/src -I$SRC/sferes2 -I$EXP $EIGEN $ODE_CFLAGS"
  for f in motor servo object environment environment_hexa; do
    run_job $CXX $rflags $WARN -I$rd/src $EIGEN $ODE_CFLAGS -c "$rd/src/ode/$f.cc" -o "$obj/$f.o"
    objs+=("$obj/$f.o")
  done
  run_job $CXX $eflags $WARN $inc -c "$EXP/hexapod.cc" -o "$obj/hexapod.o"
  run_job $CXX $eflags $WARN $inc -c "$HERE/original_driver.cpp" -o "$obj/driver.o"
  objs+=("$obj/hexapod.o" "$obj/driver.o")
  wait_all
  $CXX $eflags -o "$WORK/bin/original-driver$name" "${objs[@]}" $ODE_LIBS -lpthread
  echo "built $WORK/bin/original-driver$name"
}
VARIANTS=${VARIANTS:-fidelity current-angle release release-current-angle}
for v in $VARIANTS; do
  case $v in
    fidelity) build_variant "" "$SRC/robdyn" "$FID_ROBDYN" "$FID_EXP" ;;
    current-angle) build_variant "-current-angle" "$SRC/robdyn-current-angle" "$FID_ROBDYN" "$FID_EXP" ;;
    release) build_variant "-release" "$SRC/robdyn" "$REL_ROBDYN" "$REL_EXP" ;;
    release-current-angle) build_variant "-release-current-angle" "$SRC/robdyn-current-angle" "$REL_ROBDYN" "$REL_EXP" ;;
    none) ;;  # extract and patch only (build_original_programs.sh compiles the rest)
    *) echo "unknown variant $v" >&2; exit 2 ;;
  esac
done
{
  echo "flags fidelity: robdyn: $FID_ROBDYN ; experiment+driver: $FID_EXP"
  echo "flags release:  robdyn: $REL_ROBDYN ; experiment+driver: $REL_EXP"
} >> "$PATCHES"
echo "patches:"; cat "$PATCHES"
