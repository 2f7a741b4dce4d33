// WriteFileAtomically: readers see the old content or the new, never a mix, and a write that
// fails before its rename leaves the old file as it was.
#include "common/util/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "tests/support/process.h"

namespace evosig::util {
namespace {

using evosig::testing::ReadFile;

class AtomicFileTest : public ::testing::Test {
 protected:
  AtomicFileTest() {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("atomic_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    path_ = dir_ / "a" / "b" / "table.csv";
  }
  ~AtomicFileTest() override { std::filesystem::remove_all(dir_); }
  // Every file in the target's directory (to catch a temporary file left behind).
  std::vector<std::string> Siblings() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_.parent_path())) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::filesystem::path dir_, path_;
};

TEST_F(AtomicFileTest, CreatesTheFileAndItsParentDirectories) {
  WriteFileAtomically(path_, "x,y\n1,2\n");
  EXPECT_EQ(ReadFile(path_), "x,y\n1,2\n");
  EXPECT_EQ(Siblings(), std::vector<std::string>{"table.csv"});
}

TEST_F(AtomicFileTest, ReplacesTheContentWholeAndLeavesNoTemporaryFile) {
  WriteFileAtomically(path_, std::string(10000, 'a'));
  WriteFileAtomically(path_, "short");  // shorter: nothing of the old content may remain
  EXPECT_EQ(ReadFile(path_), "short");
  WriteFileAtomically(path_, "");
  EXPECT_TRUE(std::filesystem::exists(path_));
  EXPECT_EQ(ReadFile(path_), "");
  EXPECT_EQ(Siblings(), std::vector<std::string>{"table.csv"});
}

TEST_F(AtomicFileTest, UntilTheRenameReadersSeeTheOldContent) {
  WriteFileAtomically(path_, "old");
  std::string seen;
  WriteFileAtomically(path_, "new", [&] { seen = ReadFile(path_); });
  EXPECT_EQ(seen, "old");
  EXPECT_EQ(ReadFile(path_), "new");
}

TEST_F(AtomicFileTest, ACrashBeforeTheRenameLeavesTheOldFile) {
  WriteFileAtomically(path_, "old");
  EXPECT_THROW(WriteFileAtomically(path_, "new", [] { throw std::runtime_error("killed"); }), std::runtime_error);
  EXPECT_EQ(ReadFile(path_), "old");
}

TEST_F(AtomicFileTest, AFailedWriteThrowsNamingTheFileAndLeavesTheOldFile) {
  WriteFileAtomically(path_, "old");
  // The temporary file's name taken by a directory: it cannot be opened for writing (even as root).
  std::filesystem::create_directory(path_.string() + ".tmp");
  try {
    WriteFileAtomically(path_, "new");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("table.csv"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadFile(path_), "old");
}

}  // namespace
}  // namespace evosig::util
