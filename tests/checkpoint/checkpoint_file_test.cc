#include "master/checkpoint/checkpoint_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/process.h"

namespace evosig::checkpoint {
namespace {

v1::Checkpoint Sample(std::uint64_t sequence) {
  v1::Checkpoint c;
  c.set_format_version(kCheckpointFormatVersion);
  c.set_sequence(sequence);
  c.set_evaluations_done(100 * sequence);
  auto* job = c.add_jobs();
  job->set_replicate(3);
  job->mutable_evolution()->set_evaluations(42);
  return c;
}

std::filesystem::path FreshDir(const std::string& name) {
  auto dir = std::filesystem::path(::testing::TempDir()) / ("ckpt_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckpointFile, RoundTripsExactly) {
  const auto c = Sample(7);
  const auto back = DecodeCheckpoint(EncodeCheckpoint(c), "x");
  EXPECT_EQ(back.SerializeAsString(), c.SerializeAsString());
}

TEST(CheckpointFile, DetectsCorruptionTruncationAndForeignFiles) {
  std::string bytes = EncodeCheckpoint(Sample(1));
  std::string flipped = bytes;
  flipped[flipped.size() - 3] ^= 0x10;
  EXPECT_NE(ErrorOf([&] { DecodeCheckpoint(flipped, "f"); }).find("checksum"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { DecodeCheckpoint(bytes.substr(0, bytes.size() - 5), "t"); }).find("truncated"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { DecodeCheckpoint(bytes.substr(0, 10), "t"); }).find("truncated"), std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              DecodeCheckpoint("hello, this is not a checkpoint at all", "n");
            }).find("not an evosig checkpoint"),
            std::string::npos);
}

TEST(CheckpointFile, NewerFormatVersionIsAClearError) {
  std::string bytes = EncodeCheckpoint(Sample(1));
  const std::uint32_t newer = kCheckpointFormatVersion + 1;
  std::memcpy(bytes.data() + 8, &newer, sizeof newer);
  const std::string error = ErrorOf([&] { DecodeCheckpoint(bytes, "new.pb"); });
  EXPECT_NE(error.find("format version 2, newer than this evosig's 1"), std::string::npos) << error;
}

TEST(CheckpointFile, KeepsTheNewestKAndLoadsTheNewestValid) {
  const auto dir = FreshDir("keep");
  for (std::uint64_t s = 0; s < 6; ++s) WriteCheckpoint(dir, Sample(s), 3);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().extension() == ".pb";
  EXPECT_EQ(files, 3);
  EXPECT_EQ(LoadNewestCheckpoint(dir).sequence(), 5u);
  // Corrupt the newest: the previous one is used.
  {
    std::fstream f(dir / "ckpt-0000000005.pb", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('\x7f');
  }
  EXPECT_EQ(LoadNewestCheckpoint(dir).sequence(), 4u);
  // A leftover temporary file of an interrupted write is ignored.
  std::ofstream(dir / "ckpt-0000000006.pb.tmp") << "partial";
  EXPECT_EQ(LoadNewestCheckpoint(dir).sequence(), 4u);
}

TEST(CheckpointFile, MissingOrEmptyDirectoryIsAClearError) {
  const auto dir = FreshDir("missing");
  EXPECT_NE(ErrorOf([&] { LoadNewestCheckpoint(dir); }).find("no checkpoint directory"), std::string::npos);
  std::filesystem::create_directories(dir);
  EXPECT_NE(ErrorOf([&] { LoadNewestCheckpoint(dir); }).find("no checkpoint in"), std::string::npos);
  std::ofstream(dir / "ckpt-0000000001.pb") << "garbage";
  EXPECT_NE(ErrorOf([&] { LoadNewestCheckpoint(dir); }).find("every file is corrupt"), std::string::npos);
}

}  // namespace
}  // namespace evosig::checkpoint
