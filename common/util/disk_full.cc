#include "common/util/disk_full.h"

#include <sys/statvfs.h>

#include <cerrno>
#include <string>

namespace evosig::util {

namespace {

std::string Message(const std::filesystem::path& file, std::uint64_t needed) {
  return "no space left on the device: cannot write " + file.string() + " (it needs " + std::to_string(needed) +
         " bytes; " + std::to_string(FreeBytes(file)) + " bytes are free there)";
}

}  // namespace

DiskFull::DiskFull(const std::filesystem::path& file, std::uint64_t bytes_needed)
    : std::runtime_error(Message(file, bytes_needed)), file_(file), bytes_needed_(bytes_needed) {}

bool IsNoSpace(int error) { return error == ENOSPC || error == EDQUOT; }

std::uint64_t FreeBytes(const std::filesystem::path& path) {
  std::filesystem::path at = path;
  std::error_code ec;
  while (!at.empty() && !std::filesystem::is_directory(at, ec)) at = at.parent_path();
  struct statvfs s {};
  if (statvfs(at.empty() ? "." : at.c_str(), &s) != 0) return 0;
  return static_cast<std::uint64_t>(s.f_bavail) * s.f_frsize;
}

}  // namespace evosig::util
