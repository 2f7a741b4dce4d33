#include "common/eval/trace_csv.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "common/util/disk_full.h"
#include "common/util/shortest_number.h"

namespace evosig::eval {

// Written to PATH.tmp and renamed by Close(): a trace cut short (a full disk, a crash) never stands
// where a complete one is expected, and an earlier trace at PATH stays whole until the new one is.
CsvTraceWriter::CsvTraceWriter(const std::string& path) : path_(path), out_(path + ".tmp") {
  if (!out_) throw std::runtime_error("cannot open trace file " + path + ".tmp");
  std::string header = "time";
  for (int leg = 0; leg < control::kLegs; ++leg)
    for (int j = 1; j <= 3; ++j) header += fmt::format(",target_leg{}_s{}", leg, j);
  for (int leg = 0; leg < control::kLegs; ++leg)
    for (int j = 1; j <= 3; ++j) header += fmt::format(",angle_leg{}_s{}", leg, j);
  header += ",torso_x,torso_y,torso_z,torso_qw,torso_qx,torso_qy,torso_qz";
  for (int leg = 0; leg < control::kLegs; ++leg) header += fmt::format(",contact_leg{}", leg);
  // The leg segments after the original columns, which bench/original/compare.py reads by name.
  for (int leg = 0; leg < control::kLegs; ++leg)
    for (const char* segment : kSegmentNames)
      for (const char* field : {"x", "y", "z", "qw", "qx", "qy", "qz"})
        header += fmt::format(",leg{}_{}_{}", leg, segment, field);
  header += '\n';
  Put(header);
}

void CsvTraceWriter::OnControlStep(const TraceSample& s) {
  std::string row = fmt::format("{:.3f}", s.time);
  auto add = [&row](double v) {
    row += ',';
    row += util::ShortestNumber(v);
  };
  for (double v : s.targets) add(v);
  for (double v : s.angles) add(v);
  for (double v : s.torso_position) add(v);
  for (double v : s.torso_quaternion) add(v);
  for (bool c : s.contacts) row += c ? ",1" : ",0";
  for (std::size_t b = 1; b < s.bodies.size(); ++b) {
    for (double v : s.bodies[b].position) add(v);
    for (double v : s.bodies[b].quaternion) add(v);
  }
  row += '\n';
  Put(row);
}

void CsvTraceWriter::Put(const std::string& text) {
  bytes_ += text.size();
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out_ && error_ == 0) error_ = errno;  // the first failure's reason, before anything overwrites it
}

void CsvTraceWriter::Close() {
  const std::string tmp = path_ + ".tmp";
  errno = 0;
  out_.close();
  if (!out_) {
    const int error = error_ != 0 ? error_ : errno;
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    if (util::IsNoSpace(error)) throw util::DiskFull(path_, bytes_);
    throw std::runtime_error("cannot write trace file " + path_ + ": " + std::strerror(error));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp + " to " + path_ + ": " + ec.message());
}

}  // namespace evosig::eval
