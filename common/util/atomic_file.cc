#include "common/util/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "common/util/disk_full.h"

namespace evosig::util {

void SyncDirectory(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content,
                         const std::function<void()>& before_rename) {
  AtomicFileWriter writer(path);
  writer.Append(content);
  writer.Commit(before_rename);
}

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path) : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot write " + tmp_ + ": " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(tmp_.c_str());
}

void AtomicFileWriter::Append(std::string_view bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = errno;
      if (IsNoSpace(error)) throw DiskFull(path_, bytes_ + bytes.size());  // the destructor removes the tmp
      throw std::runtime_error("cannot write " + tmp_ + ": " + std::strerror(error));
    }
    written += static_cast<std::size_t>(n);
  }
  bytes_ += bytes.size();
}

void AtomicFileWriter::Commit(const std::function<void()>& before_rename) {
  // A failed fsync is not retried: the page cache may already have dropped the data.
  if (::fsync(fd_) != 0) {
    const int error = errno;
    if (IsNoSpace(error)) throw DiskFull(path_, bytes_);
    throw std::runtime_error("cannot sync " + tmp_ + ": " + std::strerror(error));
  }
  ::close(fd_);
  fd_ = -1;
  if (before_rename) before_rename();
  std::error_code error;
  std::filesystem::rename(tmp_, path_, error);
  if (error) throw std::runtime_error("cannot rename " + tmp_ + " to " + path_.string() + ": " + error.message());
  SyncDirectory(path_.parent_path());
}

}  // namespace evosig::util
