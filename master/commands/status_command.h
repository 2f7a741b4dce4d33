// `evosig-master status DIR`: DIR/status.json, printed readably, from any shell that sees the
// directory (a login node, another machine on the shared file system).
#pragma once

#include <filesystem>
#include <string>

#include "proto/status.pb.h"

namespace evosig::commands {

// A status still marked running whose last update is older than this many update intervals (or
// whose master process is gone, when it ran on this host) is stale: the master is not running.
inline constexpr double kStaleIntervals = 5;
inline constexpr double kStaleMinimumSeconds = 15;

bool StatusIsStale(const v1::RunStatus& status, double now_unix);
// The readable text.
std::string FormatStatus(const v1::RunStatus& status, double now_unix);

// 0 when the master is running, 1 when it is not (stopped, finished, or stale), 2 when DIR has no
// readable status.json.
int StatusCommand(const std::filesystem::path& run_dir);

}  // namespace evosig::commands
