// Diagnostics on stderr: stdout carries only a command's output (the JSON result of
// `evosig-worker eval`, the text of `evosig-master status`), so it can be piped and parsed.
#pragma once

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <string>

namespace evosig::util {

inline void LogToStderr(const std::string& name) { spdlog::set_default_logger(spdlog::stderr_color_mt(name)); }

}  // namespace evosig::util
