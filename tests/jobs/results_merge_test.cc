// MergeResults over hand-written part files: the final tables are the header and the parts in the
// config's order (encodings as listed, then replicate, then scenario), whatever order the jobs
// wrote their parts in.
#include "master/jobs/results_merge.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <string_view>

#include "master/analysis/result_schema.h"
#include "master/config/config.h"
#include "master/jobs/evolution_job.h"
#include "master/jobs/recovery_job.h"
#include "master/jobs/signature_job.h"
#include "tests/support/process.h"

namespace evosig::jobs {
namespace {

using evosig::testing::ReadFile;
using evosig::testing::TreeContents;

// Two encodings, deliberately not in enum or alphabetical order, two replicates, three scenarios.
v1::ExperimentConfig TwoByTwo() {
  auto c = config::Preset("smoke");
  c.clear_encodings();
  c.add_encodings(v1::ENCODING_SUPG);
  c.add_encodings(v1::ENCODING_DIRECT);
  c.set_replicates(2);
  return c;
}

std::filesystem::path FreshDir(const std::string& name) {
  auto dir = std::filesystem::path(::testing::TempDir()) / ("merge_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

void WritePart(const config::ExperimentContext& c, const std::string& name) {
  std::filesystem::create_directories(c.parts_dir);
  std::ofstream(c.parts_dir / name, std::ios::binary) << name << ",row 1\n" << name << ",row 2\n";
}

// Every part file of the evolution, signature and recovery tables, in the merge's order.
std::vector<std::string> AllParts() {
  std::vector<std::string> names;
  for (const char* encoding : {"supg", "direct"})
    for (const char* r : {"r00", "r01"}) {
      const std::string label = std::string(encoding) + "_" + r;
      names.push_back("evolution_" + label + ".csv");
      names.push_back("signature_" + label + ".csv");
      for (int s = 1; s <= 3; ++s) names.push_back("recovery_" + label + "_s" + std::to_string(s) + ".csv");
    }
  return names;
}

TEST(MergeResults, PartsFollowTheHeaderInTheConfigsOrder) {
  const auto dir = FreshDir("order");
  const config::ExperimentContext c(TwoByTwo(), dir);
  for (const char* name :
       {"evolution_direct_r01.csv", "evolution_supg_r01.csv", "evolution_direct_r00.csv", "evolution_supg_r00.csv"})
    WritePart(c, name);
  MergeResults(c);
  std::string expected = analysis::schema::HeaderLine(analysis::schema::kEvolution) + "\n";
  for (const char* name :
       {"evolution_supg_r00.csv", "evolution_supg_r01.csv", "evolution_direct_r00.csv", "evolution_direct_r01.csv"})
    expected += std::string(name) + ",row 1\n" + name + ",row 2\n";
  EXPECT_EQ(ReadFile(c.results_dir / "evolution.csv"), expected);
  std::filesystem::remove_all(dir);
}

TEST(MergeResults, TablesAreByteIdenticalWhateverOrderThePartsWereWrittenIn) {
  const auto forward_dir = FreshDir("forward"), backward_dir = FreshDir("backward");
  const config::ExperimentContext forward(TwoByTwo(), forward_dir), backward(TwoByTwo(), backward_dir);
  auto names = AllParts();
  for (const auto& name : names) WritePart(forward, name);
  std::reverse(names.begin(), names.end());
  for (const auto& name : names) WritePart(backward, name);
  MergeResults(forward);
  MergeResults(backward);
  std::filesystem::remove_all(forward.parts_dir);
  std::filesystem::remove_all(backward.parts_dir);
  const auto tables = TreeContents(forward.results_dir);
  EXPECT_EQ(tables.size(), 3u);  // evolution, signature, recovery
  EXPECT_EQ(tables, TreeContents(backward.results_dir));
  // Recovery parts: scenario varies fastest, inside replicate, inside encoding.
  const std::string recovery = ReadFile(forward.results_dir / "recovery.csv");
  EXPECT_EQ(recovery.rfind(analysis::schema::HeaderLine(analysis::schema::kRecovery), 0), 0u);
  EXPECT_LT(recovery.find("recovery_supg_r00_s3"), recovery.find("recovery_supg_r01_s1"));
  EXPECT_LT(recovery.find("recovery_supg_r01_s3"), recovery.find("recovery_direct_r00_s1"));
  std::filesystem::remove_all(forward_dir);
  std::filesystem::remove_all(backward_dir);
}

TEST(MergeResults, AMissingPartIsSkippedAndATableWithNoPartsIsNotWritten) {
  const auto dir = FreshDir("missing");
  const config::ExperimentContext c(TwoByTwo(), dir);
  WritePart(c, "signature_direct_r00.csv");
  WritePart(c, "signature_supg_r01.csv");
  MergeResults(c);
  EXPECT_EQ(ReadFile(c.results_dir / "signature.csv"),
            analysis::schema::HeaderLine(analysis::schema::kSignature) +
                "\nsignature_supg_r01.csv,row 1\nsignature_supg_r01.csv,row 2\n"
                "signature_direct_r00.csv,row 1\nsignature_direct_r00.csv,row 2\n");
  for (const char* table :
       {"evolution.csv", "champions.csv", "gait_frequency.csv", "recovery.csv", "recovery_summary.csv"})
    EXPECT_FALSE(std::filesystem::exists(c.results_dir / table)) << table;
  for (const auto& e : std::filesystem::directory_iterator(c.results_dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  std::filesystem::remove_all(dir);
}

TEST(ResultSchema, DeclaresEveryTableOnceAndWritesItsHeaderAndJson) {
  std::set<std::string_view> files;
  for (const analysis::schema::Table* t : analysis::schema::kTables) {
    EXPECT_TRUE(files.insert(t->file).second) << t->file;
    std::set<std::string_view> columns(t->columns.begin(), t->columns.end());
    EXPECT_EQ(columns.size(), t->columns.size()) << t->file << " names a column twice";
  }
  EXPECT_EQ(analysis::schema::HeaderLine(analysis::schema::kChampions),
            "encoding,replicate,displacement,angle,gait,cppn_neurons,cppn_connections");
  const std::string json = analysis::schema::SchemaJson();
  EXPECT_NE(json.find("\"champions.csv\": [\"encoding\", \"replicate\", \"displacement\", \"angle\", \"gait\", "
                      "\"cppn_neurons\", \"cppn_connections\"]"),
            std::string::npos)
      << json;
  EXPECT_EQ(json.front(), '{');
}

}  // namespace
}  // namespace evosig::jobs
