// evosig instrumentation for the authors' programs (bench/original/build_original_programs.sh).
// Not theirs. Debian 12's ODE 0.16 is built with its internal checks on. A simulation that blows up
// (a body thrown to ~1e300 m, or NaN) fails one in the hash space's collide() ("aabbBound >=
// dMinIntExact && aabbBound < dMaxIntExact", collision_space.cpp), which aborts the whole program:
// one such genome ended a 200-generation run at its generation 4. Two changes make it a dead robot,
// as evosig counts the same case (common/eval/evaluate.cc: an OdeError kills, DEATH_REASON_NON_FINITE):
//  - checked_space_collide, called by robdyn's Environment::next_step instead of dSpaceCollide: when a
//    geom's box is not finite or lies beyond 1e6 m, it throws an int before the space is locked (an
//    exception out of collide() leaves the space locked, and destroying a locked space is an error
//    again, thrown from a destructor: std::terminate). The hash space's cells are at least 0.125 m, so
//    its check fails only beyond 2^31 * 0.125 m = 2.7e8 m: the 1e6 m bound always comes first; between
//    the two, the original would have gone on with a robot more than 1,000 km away after 5 s.
//  - ODE's error and debug handlers throw an int too (any other internal error, e.g. in dWorldStep).
// The authors' own Simu constructor catches an int (`catch (int e)`: covered distance -10002, "Dirty
// way to prevent selection on this robot"), so the individual is dead and the run goes on. Messages
// ("LCP internal error") are left to ODE: they are not fatal.
#ifndef EVOSIG_ODE_ERRORS_HPP_
#define EVOSIG_ODE_ERRORS_HPP_

#include <ode/ode.h>

#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace evosig_bench {
[[noreturn]] inline void throw_ode_error(int errnum, const char* msg, va_list ap) {
  std::fprintf(stderr, "evosig: ODE error %d (the robot is dead): ", errnum);
  std::vfprintf(stderr, msg, ap);
  std::fprintf(stderr, "\n");
  throw errnum;
}
struct InstallOdeErrorHandlers {
  InstallOdeErrorHandlers() {
    dSetErrorHandler(throw_ode_error);
    dSetDebugHandler(throw_ode_error);
  }
};
static InstallOdeErrorHandlers install_ode_error_handlers;

// Not finite, or beyond the limit. The exponent bits are tested, not `v <= limit`: the authors'
// release flags (-ffast-math, so -ffinite-math-only) let the compiler assume that no NaN reaches
// a comparison, and one built with them would let a NaN box through.
inline bool finite_within(double v, double limit) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (((bits >> 52) & 0x7ff) == 0x7ff) return false;  // inf or NaN
  return std::fabs(v) <= limit;
}

inline void checked_space_collide(dSpaceID space, void* data, dNearCallback* callback) {
  const double limit = 1e6;  // m
  for (int i = 0, n = dSpaceGetNumGeoms(space); i < n; ++i) {
    dGeomID g = dSpaceGetGeom(space, i);
    if (dGeomGetClass(g) == dPlaneClass) continue;  // the ground: an infinite box by design
    dReal box[6];
    dGeomGetAABB(g, box);
    for (dReal v : box) {
      if (!finite_within(v, limit)) {
        std::fprintf(stderr, "evosig: a geom's box reaches %g m (the robot is dead)\n", static_cast<double>(v));
        throw 3;
      }
    }
  }
  dSpaceCollide(space, data, callback);
}
}  // namespace evosig_bench

#endif
