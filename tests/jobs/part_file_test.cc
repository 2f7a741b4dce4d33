// PartFile: the append-only rows of one job, synced before a checkpoint records their size and cut
// back to that size on resume, whatever a crash left after it.
#include "master/jobs/part_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "tests/support/process.h"

namespace evosig::jobs {
namespace {

using evosig::testing::ReadFile;

class PartFileTest : public ::testing::Test {
 protected:
  PartFileTest() {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("part_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    path_ = dir_ / "parts" / "evolution_supg_r00.csv";  // the parent is created by PartFile
  }
  ~PartFileTest() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_, path_;
};

TEST_F(PartFileTest, AppendedLinesEndInNewlinesAndSizeCountsEveryByte) {
  PartFile part(path_);
  EXPECT_EQ(part.size(), 0u);
  part.AppendLine("a,1");
  part.AppendLine("");
  part.AppendLine("bb,22");
  EXPECT_EQ(part.size(), 4u + 1u + 6u);
  part.Sync();
  EXPECT_EQ(ReadFile(path_), "a,1\n\nbb,22\n");
  EXPECT_EQ(std::filesystem::file_size(path_), part.size());
}

TEST_F(PartFileTest, SyncPutsEveryAppendedRowOnDiskWhileTheFileStaysOpen) {
  PartFile part(path_);
  part.AppendLine("row 1");
  part.Sync();
  EXPECT_EQ(ReadFile(path_), "row 1\n");
  part.AppendLine("row 2");
  part.Sync();
  EXPECT_EQ(ReadFile(path_), "row 1\nrow 2\n");
}

TEST_F(PartFileTest, ReopeningAppendsAfterWhatIsThere) {
  {
    PartFile part(path_);
    part.AppendLine("first");
  }
  PartFile again(path_);
  EXPECT_EQ(again.size(), 6u);
  again.AppendLine("second");
  again.Sync();
  EXPECT_EQ(again.size(), 13u);
  EXPECT_EQ(ReadFile(path_), "first\nsecond\n");
}

TEST_F(PartFileTest, TruncateToDropsWhatWasWrittenAfterTheCheckpointAfterACrash) {
  std::uint64_t marked = 0;
  {
    PartFile part(path_);
    part.AppendLine("gen 0");
    part.AppendLine("gen 1");
    part.Sync();
    marked = part.size();  // what the checkpoint records
    part.AppendLine("gen 2");
    part.Sync();
  }
  // The crash also left half a row behind.
  std::ofstream(path_, std::ios::app | std::ios::binary) << "gen 3,trunc";
  PartFile resumed(path_);  // as a restored job opens it, then cuts it back
  resumed.TruncateTo(marked);
  EXPECT_EQ(resumed.size(), marked);
  EXPECT_EQ(ReadFile(path_), "gen 0\ngen 1\n");
  resumed.AppendLine("gen 2 again");
  resumed.Sync();
  EXPECT_EQ(ReadFile(path_), "gen 0\ngen 1\ngen 2 again\n");
  EXPECT_EQ(resumed.size(), std::filesystem::file_size(path_));
}

TEST_F(PartFileTest, TruncateToMoreThanTheFileHoldsThrowsAndNamesBothSizes) {
  PartFile part(path_);
  part.AppendLine("abc");
  part.Sync();
  try {
    part.TruncateTo(100);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("4 bytes"), std::string::npos) << what;
    EXPECT_NE(what.find("100"), std::string::npos) << what;
  }
  EXPECT_EQ(ReadFile(path_), "abc\n");
}

TEST_F(PartFileTest, AMovedPartFileKeepsAppendingToTheSameFile) {
  PartFile part(path_);
  part.AppendLine("one");
  PartFile moved(std::move(part));
  moved.AppendLine("two");
  PartFile assigned;
  assigned = std::move(moved);
  assigned.AppendLine("three");
  assigned.Sync();
  EXPECT_EQ(assigned.path(), path_);
  EXPECT_EQ(assigned.size(), 14u);
  EXPECT_EQ(ReadFile(path_), "one\ntwo\nthree\n");
}

TEST_F(PartFileTest, ToHexIsLowercaseWithLeadingZeros) {
  EXPECT_EQ(ToHex(std::string("\x00\x0f\xa0\xff", 4)), "000fa0ff");
  EXPECT_EQ(ToHex(""), "");
}

}  // namespace
}  // namespace evosig::jobs
