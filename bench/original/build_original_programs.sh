#!/usr/bin/env bash
# Builds, from the same public snapshots as build_original.sh (which it calls to extract and patch them):
#   bin/operator-oracle       bench/original/operator_oracle.cpp over the authors' genome classes
#                             (nn2 DnnFF in gen::Hnn with the SUPG Params, sferes2-2014 EvoFloat)
#   bin/hexa_supg_hyperneat   the authors' full SUPG program (sferes2-2014 NSGA-II), for the evolution oracle
#   bin/hexa_coupledcpgwithfb_hyperneat   (ONLY=cpgfb) the authors' CPG-f/b program of GECCO16 @ 5ff35cf, with
#                             its own pins: sferes2 f731bfb (--sferes2 GITDIR), nn2 c1cadd9, robdyn d997dac
#
#   bench/original/build_original_programs.sh [--work DIR] [--robdyn-sferes GITDIR] [--robdyn GITDIR] [--nn2 GITDIR]
#       [--gecco GITDIR]   (resibots/tarapore_2016_gecco, or TARAPORE_GECCO_GIT; cloned when absent)
#   (ONLY="oracle" or ONLY="supg" builds one; ORIGINAL_NB_GEN, default 200, is the generation count)
#
# Patches on top of build_original.sh's (each listed in WORK/src/PATCHES.txt):
#   7. params_only.hpp: the verbatim lines 'struct Params' .. its closing '};' of hexa_supg_hyperneat.cpp
#      (the oracle needs no robot, globals or init_simu); direct_params.hpp: the same lines of the
#      authors' Direct experiment (tarapore_2016_gecco@2819c9b exp/hexa_coupledcpg_direct/
#      hexa_coupledcpg_direct.cpp), renamed DirectParams, 'static const float' -> 'static constexpr float'
#      (C++11 refuses an in-class float initialiser without constexpr; g++ 4.x accepted it)
#   8. hexa_supg_hyperneat.cpp: Params::pop::nb_gen 10001 -> ORIGINAL_NB_GEN (the only change to the run)
#   9. pareto_front_constrsort.hpp: one call added at the end of ParetoFrontConstraintSort::refresh,
#      evosig_log_population(ea) (bench/original/evosig_population_log.hpp): writes the parents' objectives,
#      positions and CPPN sizes to RESDIR/population.dat after every epoch; it reads, never writes
#  10. robdyn environment.hh: Environment::next_step calls checked_space_collide (bench/original/
#      evosig_ode_errors.hpp) instead of dSpaceCollide, and ODE's error handlers throw: a simulation that
#      blew up throws an int, which the authors' Simu catches (the robot is dead), instead of failing an
#      ODE check that aborts the program (Debian's ODE has its checks on; one such genome ended a run)
# Build: -DNO_PARALLEL (sferes2-2014's parallel.hpp needs TBB's task_scheduler_init, which Debian 12's
# oneTBB no longer has; eval::Eval then evaluates one individual after another, as eval::Parallel's
# p_for would in a single thread), -DNO_OSG -DNO_MPI -DEIGEN3_ENABLED -DNDEBUG, the fidelity flags of
# build_original.sh (-O2 -ffp-contract=off). Requires, beyond build_original.sh's packages, Debian 12's
# libboost-{serialization,filesystem,program-options,system,thread}1.74-dev and libtbb-dev (one header,
# <tbb/parallel_reduce.h>, is included unconditionally by hexa_supg_hyperneat.cpp; nothing of it is used).
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
WORK=${EVOSIG_ORIGINAL_WORK:-/tmp/evosig-original}
PASS=()
GECCO_GIT=${TARAPORE_GECCO_GIT:-}
SFERES2_GIT=${SFERES2_GIT:-}
GECCO_COMMIT=2819c9bf8871d4e5491c05dedec8d4b7449d501a  # "added the exp": the Direct experiment (removed by later commits)
while [ $# -gt 0 ]; do
  case "$1" in
    --work) WORK=$2; PASS+=("$1" "$2"); shift 2 ;;
    --robdyn-sferes) PASS+=("$1" "$2"); shift 2 ;;
    --robdyn) ROBDYN_GITDIR=$2; PASS+=("$1" "$2"); shift 2 ;;
    --nn2) NN2_GITDIR=$2; PASS+=("$1" "$2"); shift 2 ;;
    --gecco) GECCO_GIT=$2; shift 2 ;;
    --sferes2) SFERES2_GIT=$2; shift 2 ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
NB_GEN=${ORIGINAL_NB_GEN:-200}
# The CPG-f/b program's population (Params::pop::size, 100 in the authors' code): another one builds
# bin/hexa_coupledcpgwithfb_hyperneat_popN (the evolution oracle's --population N, both sides).
CPGFB_POP=${ORIGINAL_CPGFB_POP:-100}
# ORIGINAL_CPGFB_FIXED_DUTY=1: the CPG-f/b program without its duty-factor output (two CPPN outputs, duty
# factor 0.5, as in the paper and evosig), as bin/hexa_coupledcpgwithfb_hyperneat_duty05[_popN].
CPGFB_FIXED_DUTY=${ORIGINAL_CPGFB_FIXED_DUTY:-0}
# ORIGINAL_CPGFB_UNCONSTRAINED=1: without nn2-DT's hard-coded CONSTRAINED_SUPG, i.e. with nn2-2014's CPPN
# mutations (bin/..._nn2014); both together are the paper's CPG-f/b with the 2015 operators.
CPGFB_UNCONSTRAINED=${ORIGINAL_CPGFB_UNCONSTRAINED:-0}
# ORIGINAL_CPGFB_X87=1: compiled with -mfpmath=387 (bin/..._x87), to measure how far the program's own
# results move when only the rounding of its float arithmetic changes (evolved_compare.py --x87).
CPGFB_X87=${ORIGINAL_CPGFB_X87:-0}
# ORIGINAL_CPGFB_TRACE=1: writes every controller call to evosig_trace.dat (bin/..._trace; view runs only).
CPGFB_TRACE=${ORIGINAL_CPGFB_TRACE:-0}
ONLY=${ONLY:-oracle supg}
VARIANTS=none "$HERE/build_original.sh" --work "$WORK" "${PASS[@]}" > /dev/null
WORK=$(cd "$WORK" && pwd)
SRC=$WORK/src
EXP=$SRC/sferes2/exp/hexa_supg_hyperneat
PATCHES=$SRC/PATCHES.txt

patch_sed() {  # $1 = file, $2 = sed expression, $3 = reason; fails if the file does not change
  local file=$1 expr=$2 why=$3 before
  before=$(md5sum < "$file")
  sed -i -e "$expr" "$file"
  [ "$(md5sum < "$file")" != "$before" ] || { echo "patch did not apply: $file: $expr" >&2; exit 1; }
  printf '%s: %s  -- %s\n' "${file#$SRC/}" "$expr" "$why" >> "$PATCHES"
}

# 7. Params alone.
sed -n '/^struct Params$/,/^};$/p' "$EXP/hexa_supg_hyperneat.cpp" > "$EXP/params_only.hpp"
grep -q 'm_rate_add_conn' "$EXP/params_only.hpp" || { echo "Params not found" >&2; exit 1; }
echo "exp/hexa_supg_hyperneat/params_only.hpp: verbatim lines 'struct Params' .. '};' of hexa_supg_hyperneat.cpp" >> "$PATCHES"
if [ -z "$GECCO_GIT" ]; then
  [ -d "$WORK/git/tarapore_2016_gecco.git" ] || git clone --bare --quiet https://github.com/resibots/tarapore_2016_gecco "$WORK/git/tarapore_2016_gecco.git"
  GECCO_GIT=$WORK/git/tarapore_2016_gecco.git
fi
[ -d "$GECCO_GIT/.git" ] && GECCO_GIT=$GECCO_GIT/.git
git --git-dir="$GECCO_GIT" show "$GECCO_COMMIT:exp/hexa_coupledcpg_direct/hexa_coupledcpg_direct.cpp" \
  | sed -n '/^struct Params$/,/^};$/p' \
  | sed -e 's/^struct Params$/struct DirectParams/' -e 's/static const float /static constexpr float /' \
        -e 's/static const mutation_t /static constexpr mutation_t /' -e 's/static const cross_over_t /static constexpr cross_over_t /' \
  > "$EXP/direct_params.hpp"
grep -q 'eta_c = 10.0f' "$EXP/direct_params.hpp" || { echo "Direct Params not found" >&2; exit 1; }
echo "exp/hexa_supg_hyperneat/direct_params.hpp: verbatim lines 'struct Params' .. '};' of tarapore_2016_gecco@$GECCO_COMMIT exp/hexa_coupledcpg_direct/hexa_coupledcpg_direct.cpp, renamed DirectParams, static const -> static constexpr for float and enum members" >> "$PATCHES"

# 8. Generation count (the only parameter changed for the evolution oracle).
patch_sed "$EXP/hexa_supg_hyperneat.cpp" \
  "s|static constexpr unsigned nb_gen = 10001; //10001;|static constexpr unsigned nb_gen = $NB_GEN; // evosig bench: was 10001|" \
  "generation count $NB_GEN instead of 10001 (evolution oracle)"
# 9. The observer.
cp "$HERE/evosig_population_log.hpp" "$EXP/"
patch_sed "$EXP/pareto_front_constrsort.hpp" \
  's|show_all(\*(this->_log_file), ea.gen());|{ show_all(*(this->_log_file), ea.gen()); evosig_log_population(ea); }|' \
  "evosig observer: write the parent population to population.dat after every epoch (reads only)"
patch_sed "$EXP/pareto_front_constrsort.hpp" 's|#define ANGLE_THRESHOLD 1.0 //DEGREES|#include "evosig_population_log.hpp"\n#define ANGLE_THRESHOLD 1.0 //DEGREES|' \
  "include of the observer"
# 10. A blown-up simulation kills the robot, not the program.
patch_ode_errors() {  # $1 = robdyn/src/ode
  cp "$HERE/evosig_ode_errors.hpp" "$1/"
  patch_sed "$1/environment.hh" 's|^#include <ode/ode.h>$|#include <ode/ode.h>\n#include "evosig_ode_errors.hpp"|' \
    "include of evosig's ODE error handling"
  patch_sed "$1/environment.hh" 's|dSpaceCollide(_space_id, (void \*)this, &_near_callback);|evosig_bench::checked_space_collide(_space_id, (void *)this, \&_near_callback);|' \
    "evosig: a geom's box beyond 1e6 m or not finite throws an int before collide() (the authors' Simu catches it: dead robot), and ODE errors throw, instead of an ODE check aborting the program"
}
patch_ode_errors "$SRC/robdyn/src/ode"

ODE_CFLAGS=$(pkg-config --cflags ode 2>/dev/null || true)
ODE_LIBS=$(pkg-config --libs ode 2>/dev/null || echo -lode)
DEFS="-DNO_OSG -DNO_MPI -DNO_PARALLEL -DEIGEN3_ENABLED -DNDEBUG"
FLAGS="-std=c++14 -O2 -ffp-contract=off $DEFS -w"
INC="-I$SRC/robdyn/src -I$SRC/sferes2 -I$EXP -I/usr/include/eigen3 $ODE_CFLAGS"
CXX=${CXX:-g++}
mkdir -p "$WORK/bin" "$WORK/obj/programs"

# The CPG-f/b program of GECCO16 (resibots/tarapore_2016_gecco @ 5ff35cf), with the commits it pins.
# Patches (listed in WORK/src-cpgfb/PATCHES.txt): the ODE 0.16 AMotor one of build_original.sh (robdyn
# d997dac's mx28.hh has the same set_axis call), boost/tr1 -> boost/tuple, nb_gen, the observer, VERSION.
# robdyn d997dac's contacts are the paper-era ones already (mu 0.8, slip 0.01; checked, not changed).
build_cpgfb() {
  local GECCO_HEAD S=$WORK/src-cpgfb
  NN2_GITDIR=${NN2_GITDIR:-${NN2_GIT:-$WORK/git/nn2.git}}; [ -d "$NN2_GITDIR/.git" ] && NN2_GITDIR=$NN2_GITDIR/.git
  ROBDYN_GITDIR=${ROBDYN_GITDIR:-${ROBDYN_GIT:-$WORK/git/robdyn.git}}; [ -d "$ROBDYN_GITDIR/.git" ] && ROBDYN_GITDIR=$ROBDYN_GITDIR/.git
  [ -n "$SFERES2_GIT" ] || { [ -d "$WORK/git/sferes2.git" ] || git clone --bare --quiet https://github.com/sferes2/sferes2 "$WORK/git/sferes2.git"; SFERES2_GIT=$WORK/git/sferes2.git; }
  [ -d "$SFERES2_GIT/.git" ] && SFERES2_GIT=$SFERES2_GIT/.git
  GECCO_HEAD=$(git --git-dir="$GECCO_GIT" rev-parse 5ff35cf)
  local sf nn rd
  sf=$(git --git-dir="$GECCO_GIT" ls-tree "$GECCO_HEAD" sferes2 | awk '{print $3}')
  nn=$(git --git-dir="$GECCO_GIT" ls-tree "$GECCO_HEAD" modules/nn2 | awk '{print $3}')
  rd=$(git --git-dir="$GECCO_GIT" ls-tree "$GECCO_HEAD" robdyn | awk '{print $3}')
  rm -rf "$S"; mkdir -p "$S/robdyn" "$S/sferes2"
  git --git-dir="$SFERES2_GIT" archive "$sf" | tar -x -C "$S/sferes2"
  mkdir -p "$S/sferes2/modules/nn2" "$S/sferes2/exp"
  git --git-dir="$NN2_GITDIR" archive "$nn" | tar -x -C "$S/sferes2/modules/nn2"
  git --git-dir="$ROBDYN_GITDIR" archive "$rd" src | tar -x -C "$S/robdyn"
  git --git-dir="$GECCO_GIT" archive "$GECCO_HEAD" exp/hexa_coupledcpgwithfb_hyperneat | tar -x -C "$S/sferes2"
  local X=$S/sferes2/exp/hexa_coupledcpgwithfb_hyperneat P=$S/PATCHES.txt
  echo "GECCO16 $GECCO_HEAD: sferes2 $sf, nn2 $nn, robdyn $rd" > "$P"
  local PATCHES=$P SRC=$S
  patch_sed "$S/robdyn/src/ode/mx28.hh" 's|dJointSetAMotorAxis(_amotor, 2, 1, \(.*\));|{ dJointSetAMotorMode(_amotor, dAMotorUser); dJointSetAMotorAxis(_amotor, 2, 1, \1); dJointSetAMotorMode(_amotor, dAMotorEuler); }|' \
    "ODE 0.16 asserts on an Euler AMotor's axis 2 relative to body 1 (build_original.sh patch 2)"
  patch_sed "$X/gen_hnn.hpp" 's|#include <boost/tr1/tuple.hpp>|#include <boost/tuple/tuple.hpp>|' "boost/tr1 no longer exists"
  patch_sed "$X/hexa_coupledcpgwithfb_hyperneat.cpp" \
    "s|static constexpr unsigned nb_gen = 10001; //10001;\$|static constexpr unsigned nb_gen = $NB_GEN; // evosig bench: was 10001|" \
    "generation count $NB_GEN instead of 10001 (evolution oracle)"
  local BIN=hexa_coupledcpgwithfb_hyperneat
  if [ "$CPGFB_FIXED_DUTY" = 1 ]; then
    # The paper's CPG-f/b (protocol §10): two CPPN outputs, duty factor fixed at 0.5. Four edits, nothing else:
    # the output count, its assert, the third output's bias connection in random(), and the duty factor
    # read as 0.0 instead of r[2] (controllerPhase.hpp maps it to (0 + 1) / 2 = 0.5).
    patch_sed "$X/hexa_coupledcpgwithfb_hyperneat.cpp" 's|static constexpr size_t nb_outputs = 3;$|static constexpr size_t nb_outputs = 2; // evosig bench: was 3 (duty factor)|' \
      "two CPPN outputs: no duty-factor output (the paper's CPG-f/b, evosig protocol section 10)"
    patch_sed "$X/gen_hnn.hpp" 's|assert(ParamsConns::dnn::nb_outputs == 3);|assert(ParamsConns::dnn::nb_outputs == 2);|' "the assert follows the output count"
    patch_sed "$X/gen_hnn.hpp" 's|^\( *\)w.random();_cppn.add_connection(_cppn.get_input(4), _cppn.get_output(2), w);$|\1// evosig bench: no third output, no bias connection to it|' \
      "random(): no bias connection to the removed third output"
    patch_sed "$X/phen_hnn.hpp" 's|dutyfactor_osc.push_back(r\[2\]);|dutyfactor_osc.push_back(0.0f); // evosig bench: duty factor 0.5|' \
      "duty factor 0.0 on the CPPN's [-1, 1] scale, 0.5 after controllerPhase.hpp's mapping (the paper's fixed duty ratio)"
    patch_sed "$X/phen_hnn.hpp" 's|assert(r.size()==3);|assert(r.size()==2);|' "the assert follows the output count"
    BIN=${BIN}_duty05
  fi
  if [ "$CPGFB_UNCONSTRAINED" = 1 ]; then
    # nn2-DT (c1cadd9, the commit GECCO16 pins) hard-codes CONSTRAINED_SUPG, which changes the CPPN's
    # mutations in every program built with it: the i2 -> o0 edges are never deleted, split or reweighted, no
    # path i2 -> .. -> o0 is added, and o0's activation function never mutates. nn2-2014 (the 2015 SUPG
    # program's, evosig's) has none of it; one line off gives its operators back.
    patch_sed "$S/sferes2/modules/nn2/gen_dnn.hpp" 's|^#define CONSTRAINED_SUPG$|// evosig bench: CONSTRAINED_SUPG off (nn2-2014 operators)|' \
      "CONSTRAINED_SUPG off: nn2-2014's CPPN mutations (evosig's), not nn2-DT's constrained ones"
    BIN=${BIN}_nn2014
  fi
  local flags=$FLAGS
  if [ "$CPGFB_TRACE" = 1 ]; then
    # A measurement build: every controller call appends t, then per leg its contact and three joint
    # targets, to evosig_trace.dat in the working directory (for --load ... view runs, not for evolution).
    patch_sed "$X/controllerPhase.cpp" 's|^#include "controllerPhase.hpp"$|#include "controllerPhase.hpp"\n#include <fstream>\n#include <iomanip>|' "trace: includes"
    patch_sed "$X/controllerPhase.cpp" 's|^        _prev_contact\[leg\] = _contact\[leg\];$|        { static std::ofstream tr("evosig_trace.dat"); if (leg == 0) tr << std::setprecision(9) << t; tr << " " << _contact[leg] << " " << _angles[leg][0] << " " << _angles[leg][1] << " " << _angles[leg][2]; if (leg == 5) tr << "\\n"; }\n        _prev_contact[leg] = _contact[leg];|' \
      "trace: t, then per leg contact and the three targets, each call"
    BIN=${BIN}_trace
  fi
  if [ "$CPGFB_X87" = 1 ]; then
    flags="$FLAGS -mfpmath=387"  # a measurement build: floats rounded from x87's 80 bits, not SSE's 32
    BIN=${BIN}_x87
  fi
  if [ "$CPGFB_POP" != 100 ]; then
    patch_sed "$X/hexa_coupledcpgwithfb_hyperneat.cpp" \
      "s|static constexpr unsigned size = 100; //population size\$|static constexpr unsigned size = $CPGFB_POP; // evosig bench: was 100|" \
      "population $CPGFB_POP instead of 100 (evolution oracle, the same on evosig's side)"
    BIN=${BIN}_pop$CPGFB_POP
  fi
  cp "$HERE/evosig_population_log.hpp" "$X/"
  patch_sed "$X/pareto_front_constrsort.hpp" \
    's|show_all(\*(this->_log_file), ea.gen());|{ show_all(*(this->_log_file), ea.gen()); evosig_log_population(ea); }|' "evosig observer"
  patch_sed "$X/pareto_front_constrsort.hpp" 's|#define ANGLE_THRESHOLD 1.0 //DEGREES|#include "evosig_population_log.hpp"\n#define ANGLE_THRESHOLD 1.0 //DEGREES|' "include of the observer"
  patch_ode_errors "$S/robdyn/src/ode"
  # C++11 and later refuse an in-class float initialiser without constexpr (g++ 4.x accepted it).
  local f
  # Headers only: a function-local 'static const float' (servo.cc) is fine and may not be constant.
  for f in $(grep -rl --include='*.hh' --include='*.hpp' 'static const \(float\|double\) [a-z_]* *=' "$S/robdyn/src/ode" "$X" || true); do
    patch_sed "$f" 's/static const \(float\|double\) \([a-z_]* *=\)/static constexpr \1 \2/g' "in-class float constant: constexpr (C++11)"
  done
  grep -q 'surface.mu = 0.8;' "$S/robdyn/src/ode/environment_hexa.cc" || { echo "robdyn $rd: unexpected contacts" >&2; exit 1; }
  local O=$WORK/obj/cpgfb inc="-I$S/robdyn/src -I$S/sferes2 -I$X -I/usr/include/eigen3 $ODE_CFLAGS" pids=()
  mkdir -p "$O"
  for f in motor servo object environment environment_hexa; do
    $CXX $flags -I$S/robdyn/src -I/usr/include/eigen3 $ODE_CFLAGS -c "$S/robdyn/src/ode/$f.cc" -o "$O/$f.o" & pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p"; done
  for f in hexapod.cc simu.cpp controllerPhase.cpp; do $CXX $flags $inc -c "$X/$f" -o "$O/${f%.*}.o"; done
  $CXX $flags $inc '-DVERSION="0.tarapore_2016_gecco-5ff35cf"' -c "$X/hexa_coupledcpgwithfb_hyperneat.cpp" -o "$O/main.o"
  $CXX $flags -o "$WORK/bin/$BIN" "$O"/{main,hexapod,simu,controllerPhase,motor,servo,object,environment,environment_hexa}.o \
    $ODE_LIBS -lboost_serialization -lboost_filesystem -lboost_program_options -lboost_system -lboost_thread -lpthread
  cp "$P" "$WORK/bin/$BIN.PATCHES.txt"  # the next variant's build replaces src-cpgfb; each binary keeps its list
  echo "built $WORK/bin/$BIN (nb_gen $NB_GEN, population $CPGFB_POP)"
}
OBJ=$WORK/obj/programs
for what in $ONLY; do
  case $what in
    oracle)
      $CXX $FLAGS -I$SRC/sferes2 -I$EXP -I/usr/include/eigen3 "$HERE/operator_oracle.cpp" -o "$WORK/bin/operator-oracle"
      echo "built $WORK/bin/operator-oracle" ;;
    supg)
      pids=()
      for f in motor servo object environment environment_hexa; do
        $CXX $FLAGS -I$SRC/robdyn/src -I/usr/include/eigen3 $ODE_CFLAGS -c "$SRC/robdyn/src/ode/$f.cc" -o "$OBJ/$f.o" & pids+=($!)
      done
      for p in "${pids[@]}"; do wait "$p"; done
      $CXX $FLAGS $INC -c "$EXP/hexapod.cc" -o "$OBJ/hexapod.o"
      # sferes2's wscript defines VERSION (its git commit); the snapshot's commit stands in for it
      $CXX $FLAGS $INC '-DVERSION="0.robdyn-sferes-a89a0f5"' -c "$EXP/hexa_supg_hyperneat.cpp" -o "$OBJ/hexa_supg_hyperneat.o"
      $CXX $FLAGS -o "$WORK/bin/hexa_supg_hyperneat" "$OBJ/hexa_supg_hyperneat.o" "$OBJ/hexapod.o" \
        "$OBJ"/{motor,servo,object,environment,environment_hexa}.o $ODE_LIBS \
        -lboost_serialization -lboost_filesystem -lboost_program_options -lboost_system -lboost_thread -lpthread
      echo "built $WORK/bin/hexa_supg_hyperneat (nb_gen $NB_GEN)" ;;
    cpgfb) build_cpgfb ;;
    *) echo "unknown ONLY entry $what" >&2; exit 2 ;;
  esac
done
