// Runs a shell command for integration tests and captures what it printed.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace evosig::testing {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline CommandResult RunCommand(const std::string& command) {
  CommandResult r{-1, ""};
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

struct SeparateOutput {
  int exit_code;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Like RunCommand, with stdout and stderr kept apart (stderr through a temporary file).
inline SeparateOutput RunCommandSeparately(const std::string& command) {
  char name[] = "/tmp/evosig-stderr-XXXXXX";
  const int fd = mkstemp(name);
  if (fd >= 0) close(fd);
  const CommandResult r = RunCommand(command + " 2>" + name + " #");  // "#": RunCommand's own 2>&1 is a comment
  SeparateOutput out{r.exit_code, r.output, ""};
  if (FILE* f = std::fopen(name, "r")) {
    std::array<char, 4096> buffer;
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0) out.err.append(buffer.data(), n);
    std::fclose(f);
  }
  std::remove(name);
  return out;
}

}  // namespace evosig::testing
