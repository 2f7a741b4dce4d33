#include "master/jobs/part_file.h"

#include <unistd.h>

#include <stdexcept>

namespace evosig {

PartFile::PartFile(std::filesystem::path path) : path_(std::move(path)) {
  std::filesystem::create_directories(path_.parent_path());
  file_ = std::fopen(path_.c_str(), "ab");
  if (!file_) throw std::runtime_error("cannot open " + path_.string() + " for appending");
  size_ = std::filesystem::file_size(path_);
}

PartFile::~PartFile() { Close(); }

PartFile::PartFile(PartFile&& other) noexcept : path_(std::move(other.path_)), file_(other.file_), size_(other.size_) {
  other.file_ = nullptr;
}

PartFile& PartFile::operator=(PartFile&& other) noexcept {
  if (this != &other) {
    Close();
    path_ = std::move(other.path_);
    file_ = other.file_;
    size_ = other.size_;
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
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fputc('\n', file_) == EOF)
    throw std::runtime_error("cannot write " + path_.string());
  size_ += line.size() + 1;
}

void PartFile::Sync() {
  if (!file_) return;
  if (std::fflush(file_) != 0 || fsync(fileno(file_)) != 0) throw std::runtime_error("cannot sync " + path_.string());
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

}  // namespace evosig
