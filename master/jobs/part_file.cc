#include "master/jobs/part_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "common/util/disk_full.h"

namespace evosig::jobs {

PartFile::PartFile(std::filesystem::path path) : path_(std::move(path)) {
  std::filesystem::create_directories(path_.parent_path());
  file_ = std::fopen(path_.c_str(), "ab");
  if (!file_) throw std::runtime_error("cannot open " + path_.string() + " for appending");
  size_ = std::filesystem::file_size(path_);
}

PartFile::~PartFile() { Close(); }

PartFile::PartFile(PartFile&& other) noexcept
    : path_(std::move(other.path_)), file_(other.file_), size_(other.size_), unsynced_(other.unsynced_) {
  other.file_ = nullptr;
}

PartFile& PartFile::operator=(PartFile&& other) noexcept {
  if (this != &other) {
    Close();
    path_ = std::move(other.path_);
    file_ = other.file_;
    size_ = other.size_;
    unsynced_ = other.unsynced_;
    other.file_ = nullptr;
  }
  return *this;
}

void PartFile::Close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

void PartFile::AppendLine(const std::string& line) {
  if (!file_) throw std::logic_error("PartFile not open");
  size_ += line.size() + 1;
  unsynced_ += line.size() + 1;
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fputc('\n', file_) == EOF) Failed("write");
}

void PartFile::Sync() {
  if (!file_) return;
  if (std::fflush(file_) != 0 || fsync(fileno(file_)) != 0) Failed("sync");
  unsynced_ = 0;
}

// What was appended since the last sync may be partly on disk: resume cuts the file back to the
// size its checkpoint recorded, so nothing here needs undoing.
void PartFile::Failed(const char* what) {
  const int error = errno;
  if (util::IsNoSpace(error)) throw util::DiskFull(path_, unsynced_);
  throw std::runtime_error(std::string("cannot ") + what + " " + path_.string() + ": " + std::strerror(error));
}

void PartFile::TruncateTo(std::uint64_t bytes) {
  Close();
  const auto actual = std::filesystem::exists(path_) ? std::filesystem::file_size(path_) : 0;
  if (actual < bytes)
    throw std::runtime_error(path_.string() + " has " + std::to_string(actual) + " bytes, fewer than the " +
                             std::to_string(bytes) + " the checkpoint recorded");
  std::filesystem::resize_file(path_, bytes);
  file_ = std::fopen(path_.c_str(), "ab");
  if (!file_) throw std::runtime_error("cannot reopen " + path_.string());
  size_ = bytes;
  unsynced_ = 0;
}

std::string ToHex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  out.reserve(2 * bytes.size());
  for (unsigned char b : bytes) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out;
}

}  // namespace evosig::jobs
