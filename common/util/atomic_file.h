// Durable atomic replacement of a file: write a temporary file in the same directory, fsync it,
// rename it over the target, fsync the directory. A crash leaves either the old or the new file,
// never half of one (write to a temporary file, fsync, rename, fsync the directory).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>

namespace evosig::util {

// Creates the parent directory if needed. Throws std::runtime_error naming the file on failure.
// `before_rename`, when given, runs between the fsync and the rename (a test hook).
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content,
                         const std::function<void()>& before_rename = {});

// The same for a file too large to hold in memory (a paper-scale result table): Append in pieces,
// then Commit (fsync, rename, fsync the directory). Destroyed without Commit, it removes its
// temporary file and the target is untouched. A full disk raises DiskFull (disk_full.h).
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  void Append(std::string_view bytes);
  // `before_rename` runs between the durable temporary file and the rename (tests simulate a crash there).
  void Commit(const std::function<void()>& before_rename = {});

 private:
  std::filesystem::path path_;
  std::string tmp_;
  int fd_ = -1;
  std::uint64_t bytes_ = 0;
};

// fsync of a directory, so a rename or an unlink in it is durable.
void SyncDirectory(const std::filesystem::path& dir);

}  // namespace evosig::util
