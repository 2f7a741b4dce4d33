// DIR/usage.textproto: what an incarnation of the master consumed (proto/usage.proto), written when
// it ends, finished or stopped. The input of `evosig-master plan --run DIR`.
#pragma once

#include <filesystem>

#include "proto/usage.pb.h"

namespace evosig::accounting {

inline constexpr const char* kUsageFileName = "usage.textproto";

// CPU seconds (user + system) of this process's reaped children: its local workers, once stopped.
double ReapedChildrenCpuSeconds();
// This process's peak resident set size.
std::uint64_t PeakResidentBytes();

void WriteUsage(const std::filesystem::path& run_dir, const v1::RunUsage& usage);
// Throws std::runtime_error naming the file when it is missing or unreadable.
v1::RunUsage ReadUsage(const std::filesystem::path& run_dir);

}  // namespace evosig::accounting
