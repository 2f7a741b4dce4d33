#include "common/eval/trace_csv.h"

#include <fmt/format.h>

#include <stdexcept>

#include "common/util/shortest_number.h"

namespace evosig {

CsvTraceWriter::CsvTraceWriter(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw std::runtime_error("cannot open trace file " + path);
  out_ << "time";
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 1; j <= 3; ++j) out_ << fmt::format(",target_leg{}_s{}", leg, j);
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 1; j <= 3; ++j) out_ << fmt::format(",angle_leg{}_s{}", leg, j);
  out_ << ",torso_x,torso_y,torso_z,torso_qw,torso_qx,torso_qy,torso_qz";
  for (int leg = 0; leg < kLegs; ++leg) out_ << ",contact_leg" << leg;
  // The leg segments after the original columns, which bench/original/compare.py reads by name.
  for (int leg = 0; leg < kLegs; ++leg)
    for (const char* segment : kSegmentNames)
      for (const char* field : {"x", "y", "z", "qw", "qx", "qy", "qz"})
        out_ << fmt::format(",leg{}_{}_{}", leg, segment, field);
  out_ << '\n';
}

void CsvTraceWriter::OnControlStep(const TraceSample& s) {
  out_ << fmt::format("{:.3f}", s.time);
  for (double v : s.targets) out_ << ',' << ShortestNumber(v);
  for (double v : s.angles) out_ << ',' << ShortestNumber(v);
  for (double v : s.torso_position) out_ << ',' << ShortestNumber(v);
  for (double v : s.torso_quaternion) out_ << ',' << ShortestNumber(v);
  for (bool c : s.contacts) out_ << ',' << (c ? 1 : 0);
  for (std::size_t b = 1; b < s.bodies.size(); ++b) {
    for (double v : s.bodies[b].position) out_ << ',' << ShortestNumber(v);
    for (double v : s.bodies[b].quaternion) out_ << ',' << ShortestNumber(v);
  }
  out_ << '\n';
}

void CsvTraceWriter::Close() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write trace file " + path_);
}

}  // namespace evosig
