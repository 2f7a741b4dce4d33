// Past one master: the smoke experiment split by encoding over two masters, joined by
// `evosig-master merge`, gives results byte-identical to one master's run of the whole experiment.
#include <gtest/gtest.h>

#include <regex>

#include "tests/support/run_command.h"
#include "tests/support/smoke_run.h"

namespace evosig {
namespace {

using namespace evosig::testing;
namespace fs = std::filesystem;

class MergeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = new Tree(RunSmoke("merge_whole", 2));
    RunSmoke("merge_part_a", 1, "preset: \"smoke\"\nencodings: [ENCODING_SUPG, ENCODING_DIRECT]\n");
    RunSmoke("merge_part_b", 1, "preset: \"smoke\"\nencodings: [ENCODING_CPG, ENCODING_CPG_FB, ENCODING_ANN]\n");
    config_ = new fs::path(fs::path(::testing::TempDir()) / "evosig_merge_whole.textproto");
    std::ofstream(*config_) << "preset: \"smoke\"\n";
  }
  static void TearDownTestSuite() {
    delete whole_;
    delete config_;
  }
  using Tree = std::vector<std::pair<std::string, std::string>>;
  static Tree* whole_;
  static fs::path* config_;

  static SeparateOutput Merge(const fs::path& out, const std::string& parts, const std::string& extra = "") {
    fs::remove_all(out);
    return RunCommandSeparately(kMaster + " merge " + out.string() + " " + parts + " --no-report " + extra);
  }
};
MergeTest::Tree* MergeTest::whole_ = nullptr;
fs::path* MergeTest::config_ = nullptr;

TEST_F(MergeTest, TwoMastersSplitByEncodingMergeIntoTheOneMastersResultsByteForByte) {
  const fs::path out = RunDirFor("merged");
  const auto r = Merge(out, RunDirFor("merge_part_a").string() + " " + RunDirFor("merge_part_b").string(),
                       "--config " + config_->string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Tree merged = TreeContents(out / "results");
  ASSERT_EQ(merged.size(), whole_->size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    EXPECT_EQ(merged[i].first, (*whole_)[i].first);
    EXPECT_TRUE(merged[i].second == (*whole_)[i].second) << "differs: " << merged[i].first;
  }
  // The merged directory is a run like any other: its report is made from it.
  const auto report = RunCommandSeparately(kMaster + " report " + out.string());
  EXPECT_EQ(report.exit_code, 0) << report.err;
  EXPECT_TRUE(fs::exists(out / "report" / "index.html"));
  EXPECT_EQ(ReadFile(out / "report" / "index.html").find("Partial report"), std::string::npos);
}

TEST_F(MergeTest, WithoutTheWholeConfigTheOrderOfTheDirectoriesGivesTheEncodingsOrder) {
  const fs::path out = RunDirFor("merged_unordered");
  const auto r = Merge(out, RunDirFor("merge_part_b").string() + " " + RunDirFor("merge_part_a").string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string config = ReadFile(out / "config.textproto");
  EXPECT_LT(config.find("ENCODING_CPG"), config.find("ENCODING_SUPG")) << config;
}

TEST_F(MergeTest, PartsThatDoNotBelongTogetherAreRefusedWithTheReason) {
  const fs::path out = RunDirFor("merged_bad");
  const auto twice = Merge(out, RunDirFor("merge_part_a").string() + " " + RunDirFor("merge_part_a").string());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("is in two parts"), std::string::npos) << twice.err;
  EXPECT_FALSE(fs::exists(out / "results" / "evolution.csv"));

  const auto missing = Merge(out, RunDirFor("merge_part_a").string(), "--config " + config_->string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("the parts hold 2 encodings"), std::string::npos) << missing.err;

  // Another seed is another experiment.
  const fs::path other = RunDirFor("merge_part_b_other_seed");
  fs::remove_all(other);
  fs::copy(RunDirFor("merge_part_b"), other, fs::copy_options::recursive);
  const std::string config = ReadFile(other / "config.textproto");
  std::ofstream(other / "config.textproto")
      << std::regex_replace(config, std::regex("\nseed: [0-9]+\n"), "\nseed: 777\n");
  ASSERT_NE(ReadFile(other / "config.textproto").find("seed: 777"), std::string::npos);
  const auto seed = Merge(out, RunDirFor("merge_part_a").string() + " " + other.string());
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_NE(seed.err.find("seed"), std::string::npos) << seed.err;
  EXPECT_NE(seed.err.find("not a part of the same experiment"), std::string::npos) << seed.err;
}

}  // namespace
}  // namespace evosig
