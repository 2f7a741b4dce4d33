// How far a job's part file had got when a checkpoint was taken.
#pragma once

#include "master/jobs/part_file.h"
#include "proto/checkpoint.pb.h"

namespace evosig::jobs {

// Syncs the file and records its size in the job's state.
inline void RecordPartFileSize(v1::JobState& state, PartFile& file) {
  file.Sync();
  auto* mark = state.add_parts();
  mark->set_name(file.path().filename().string());
  mark->set_bytes(file.size());
}

// The recorded size of the part file at `path`, 0 if the state has none.
inline std::uint64_t RecordedPartFileSize(const v1::JobState& state, const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  for (const auto& mark : state.parts())
    if (mark.name() == name) return mark.bytes();
  return 0;
}

}  // namespace evosig::jobs
