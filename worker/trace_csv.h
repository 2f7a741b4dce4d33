// Writes an evaluation's per-control-step trace as CSV (the --trace option of `evosig-worker eval`).
#pragma once

#include <fstream>
#include <string>

#include "common/eval/evaluate.h"

namespace evosig {

class CsvTraceWriter : public TraceSink {
 public:
  explicit CsvTraceWriter(const std::string& path);  // throws std::runtime_error if it cannot open
  void OnControlStep(const TraceSample& sample) override;

 private:
  std::ofstream out_;
};

}  // namespace evosig
