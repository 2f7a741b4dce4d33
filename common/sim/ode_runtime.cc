#include "common/sim/ode_runtime.h"

#include <ode/ode.h>
#include <spdlog/spdlog.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace evosig::sim {
namespace {

std::string Format(const char* prefix, int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  return std::string(prefix) + " " + std::to_string(errnum) + ": " + text;
}

// ODE calls these from deep inside its step or collision code; throwing unwinds back to the
// evaluation, which discards the whole world.
[[noreturn]] void ThrowOnError(int errnum, const char* msg, va_list ap) {
  throw OdeError(Format("ODE error", errnum, msg, ap));
}
[[noreturn]] void ThrowOnDebug(int errnum, const char* msg, va_list ap) {
  throw OdeError(Format("ODE internal error", errnum, msg, ap));
}
// Messages (e.g. "LCP internal error") are not fatal: ODE carries on, and so do we.
void LogMessage(int errnum, const char* msg, va_list ap) {
  spdlog::debug("{}", Format("ODE message", errnum, msg, ap));
}

}  // namespace

void EnsureOdeInitialized() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(ThrowOnError);
    dSetDebugHandler(ThrowOnDebug);
    dSetMessageHandler(LogMessage);
  });
  thread_local bool thread_ready = false;
  if (!thread_ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    thread_ready = true;
  }
}

}  // namespace evosig::sim
