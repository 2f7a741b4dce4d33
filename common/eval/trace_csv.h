// The trace of one evaluation as CSV, one row per control step: time, the 18 joint targets and
// angles, the torso's position and orientation, the 6 foot contacts, then the position and
// orientation of every leg segment (NaN for removed legs). `evosig-worker eval --trace` and
// `evosig-master replay` write it; the report's 3-D replays read it.
#pragma once

#include <fstream>
#include <string>

#include "common/eval/evaluate.h"

namespace evosig::eval {

inline constexpr const char* kSegmentNames[sim::kJointsPerLeg] = {"coxa", "femur", "tibia"};

class CsvTraceWriter : public TraceSink {
 public:
  explicit CsvTraceWriter(const std::string& path);  // throws std::runtime_error if it cannot open
  void OnControlStep(const TraceSample& sample) override;
  // Flushes, checks that every row reached the file and moves it into place; throws DiskFull
  // (common/util/disk_full.h) when the file system was full, std::runtime_error for another failure.
  // Either way no file is left at the path (nor its temporary).
  void Close();

 private:
  void Put(const std::string& text);
  std::string path_;
  std::ofstream out_;
  std::uint64_t bytes_ = 0;  // the whole trace so far, what a full disk would have to hold
  int error_ = 0;            // errno of the first failed write
};

}  // namespace evosig::eval
