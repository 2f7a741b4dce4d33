// Checkpoint files in DIR/checkpoint/: ckpt-<sequence>.pb, each a header (magic "EVOSIGCK", format
// version, payload length, FNV-1a-64 checksum of the payload) and the Checkpoint protobuf. Written
// atomically and durably; the newest K are kept; loading takes the newest one that validates.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "proto/checkpoint.pb.h"

namespace evosig::checkpoint {

inline constexpr std::uint32_t kCheckpointFormatVersion = 1;

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string EncodeCheckpoint(const v1::Checkpoint& checkpoint);
// Throws CheckpointError saying what is wrong (truncated, bad magic, checksum, newer format...).
v1::Checkpoint DecodeCheckpoint(const std::string& bytes, const std::string& name);

// Writes dir/ckpt-<sequence>.pb and deletes all but the newest `keep`. `before_rename` is a test
// hook run between the durable write of the temporary file and its rename.
std::filesystem::path WriteCheckpoint(const std::filesystem::path& dir, const v1::Checkpoint& checkpoint,
                                      std::uint32_t keep, const std::function<void()>& before_rename = {});

// The newest valid checkpoint. Corrupt or truncated ones are reported (log) and skipped; a
// checkpoint of a newer format version is an error, as is a missing directory or no valid file.
v1::Checkpoint LoadNewestCheckpoint(const std::filesystem::path& dir);

// The checkpoint files ckpt-N.pb in DIR with their sequence numbers N, oldest first.
std::vector<std::pair<std::uint64_t, std::filesystem::path>> CheckpointFiles(const std::filesystem::path& dir);

}  // namespace evosig::checkpoint
