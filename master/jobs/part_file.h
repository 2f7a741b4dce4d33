// A job's own slice of a result table (results/parts/<name>.csv, no header): appended as the job
// advances, and concatenated in a fixed order into the final tables (results_merge.h), so the
// tables never depend on which job finished first.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

namespace evosig::jobs {

class PartFile {
 public:
  PartFile() = default;
  explicit PartFile(std::filesystem::path path);
  ~PartFile();
  PartFile(PartFile&& other) noexcept;
  PartFile& operator=(PartFile&& other) noexcept;
  PartFile(const PartFile&) = delete;
  PartFile& operator=(const PartFile&) = delete;

  // Both throw DiskFull (common/util/disk_full.h) when the file system is full.
  void AppendLine(const std::string& line);
  // Everything appended so far reaches the disk (before a checkpoint records size()).
  void Sync();
  std::uint64_t size() const { return size_; }
  // Cuts the file back to `bytes` (resume: what the checkpoint recorded); throws if it is shorter.
  void TruncateTo(std::uint64_t bytes);
  const std::filesystem::path& path() const { return path_; }

 private:
  void Close();
  [[noreturn]] void Failed(const char* what);
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t unsynced_ = 0;  // bytes appended since the last sync: what a full disk refused at most
};

// Lowercase hex of raw bytes (the gait columns).
std::string ToHex(const std::string& bytes);

}  // namespace evosig::jobs
