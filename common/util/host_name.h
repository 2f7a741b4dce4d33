// This machine's host name, as the master's status and the worker's hello report it.
#pragma once

#include <unistd.h>

#include <string>

namespace evosig::util {

inline std::string HostName() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

}  // namespace evosig::util
