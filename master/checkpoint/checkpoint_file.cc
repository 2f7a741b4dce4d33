#include "master/checkpoint/checkpoint_file.h"

#include <fmt/format.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "common/util/atomic_file.h"
#include "common/util/fnv1a.h"
#include "common/util/proto_io.h"

namespace evosig::checkpoint {
namespace {

constexpr char kMagic[8] = {'E', 'V', 'O', 'S', 'I', 'G', 'C', 'K'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 8;

template <typename T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // little-endian hosts only, as everything evosig runs on
  out.append(bytes, sizeof(T));
}

template <typename T>
T Get(const std::string& in, std::size_t offset) {
  T value;
  std::memcpy(&value, in.data() + offset, sizeof(T));
  return value;
}

}  // namespace

std::vector<std::pair<std::uint64_t, std::filesystem::path>> CheckpointFiles(const std::filesystem::path& dir) {
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 9 || name.rfind("ckpt-", 0) != 0 || name.substr(name.size() - 3) != ".pb") continue;
    try {
      files.emplace_back(std::stoull(name.substr(5, name.size() - 8)), entry.path());
    } catch (const std::exception&) {
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string EncodeCheckpoint(const v1::Checkpoint& checkpoint) {
  std::string payload;
  {
    google::protobuf::io::StringOutputStream stream(&payload);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    checkpoint.SerializeToCodedStream(&coded);
  }
  std::string out(kMagic, sizeof kMagic);
  Put<std::uint32_t>(out, kCheckpointFormatVersion);
  Put<std::uint64_t>(out, payload.size());
  Put<std::uint64_t>(out, util::Fnv1a(payload.data(), payload.size()));
  out += payload;
  return out;
}

v1::Checkpoint DecodeCheckpoint(const std::string& bytes, const std::string& name) {
  if (bytes.size() < kHeaderBytes)
    throw CheckpointError(name + " is truncated (" + std::to_string(bytes.size()) + " bytes)");
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw CheckpointError(name + " is not an evosig checkpoint");
  const auto version = Get<std::uint32_t>(bytes, 8);
  if (version > kCheckpointFormatVersion)
    throw CheckpointError(
        fmt::format("{} has format version {}, newer than this evosig's {}: resume it with a newer "
                    "build",
                    name, version, kCheckpointFormatVersion));
  const auto length = Get<std::uint64_t>(bytes, 12);
  const auto checksum = Get<std::uint64_t>(bytes, 20);
  if (bytes.size() - kHeaderBytes != length)
    throw CheckpointError(
        fmt::format("{} is truncated: {} payload bytes of {}", name, bytes.size() - kHeaderBytes, length));
  if (util::Fnv1a(bytes.data() + kHeaderBytes, length) != checksum) throw CheckpointError(name + " fails its checksum");
  v1::Checkpoint checkpoint;
  if (!checkpoint.ParseFromArray(bytes.data() + kHeaderBytes, static_cast<int>(length)))
    throw CheckpointError(name + " does not parse as a Checkpoint");
  if (checkpoint.format_version() != version) throw CheckpointError(name + " has inconsistent format versions");
  return checkpoint;
}

std::filesystem::path WriteCheckpoint(const std::filesystem::path& dir, const v1::Checkpoint& checkpoint,
                                      std::uint32_t keep, const std::function<void()>& before_rename) {
  std::filesystem::create_directories(dir);
  const auto path = dir / fmt::format("ckpt-{:010d}.pb", checkpoint.sequence());
  util::WriteFileAtomically(path, EncodeCheckpoint(checkpoint), before_rename);
  auto files = CheckpointFiles(dir);
  if (files.size() > keep) {
    for (std::size_t i = 0; i + keep < files.size(); ++i) std::filesystem::remove(files[i].second);
    util::SyncDirectory(dir);
  }
  return path;
}

v1::Checkpoint LoadNewestCheckpoint(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw CheckpointError("no checkpoint directory " + dir.string());
  const auto files = CheckpointFiles(dir);
  if (files.empty()) throw CheckpointError("no checkpoint in " + dir.string());
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    const std::string name = it->second.string();
    try {
      return DecodeCheckpoint(util::ReadWholeFile(name), name);
    } catch (const CheckpointError& e) {
      if (std::string(e.what()).find("newer than this evosig") != std::string::npos) throw;
      spdlog::error("{}; trying the previous checkpoint", e.what());
    }
  }
  throw CheckpointError("no valid checkpoint in " + dir.string() + " (every file is corrupt)");
}

}  // namespace evosig::checkpoint
