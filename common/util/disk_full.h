// A write that failed for want of space (ENOSPC, or EDQUOT over a quota): one error that names the
// file, the bytes it needed and what is free there, so whoever reads it knows what to free and
// where. The master stops on it (its newest valid checkpoint and finished files are untouched) and
// `resume` continues once there is space again (docs/deployment.md, "A full disk").
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>

namespace evosig::util {

class DiskFull : public std::runtime_error {
 public:
  DiskFull(const std::filesystem::path& file, std::uint64_t bytes_needed);
  const std::filesystem::path& file() const { return file_; }
  std::uint64_t bytes_needed() const { return bytes_needed_; }

 private:
  std::filesystem::path file_;
  std::uint64_t bytes_needed_;
};

// Whether a failed write's errno means "no space": ENOSPC or EDQUOT.
bool IsNoSpace(int error);

// Bytes an unprivileged process may still write on the file system holding `path` (or its nearest
// existing parent); 0 when it cannot be asked.
std::uint64_t FreeBytes(const std::filesystem::path& path);

}  // namespace evosig::util
