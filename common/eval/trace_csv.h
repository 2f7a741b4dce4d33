// The trace of one evaluation as CSV, one row per control step: time, the 18 joint targets and
// angles, the torso's position and orientation, the 6 foot contacts, then the position and
// orientation of every leg segment (NaN for removed legs). `evosig-worker eval --trace` and
// `evosig-master replay` write it; the report's 3-D replays read it.
#pragma once

#include <fstream>
#include <string>

#include "common/eval/evaluate.h"

namespace evosig {

inline constexpr const char* kSegmentNames[kJointsPerLeg] = {"coxa", "femur", "tibia"};

class CsvTraceWriter : public TraceSink {
 public:
  explicit CsvTraceWriter(const std::string& path);  // throws std::runtime_error if it cannot open
  void OnControlStep(const TraceSample& sample) override;
  // Flushes and checks that every row reached the file; throws std::runtime_error if not.
  void Close();

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace evosig
