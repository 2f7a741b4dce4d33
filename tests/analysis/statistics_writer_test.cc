#include "master/analysis/statistics_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "master/analysis/csv_reader.h"
#include "tests/support/synthetic_run.h"

namespace evosig::analysis {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> ReadTree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = ReadText(entry.path());
  return files;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Small grids keep the test fast; the grid size is an option.
StatisticsOptions SmallGrid() {
  StatisticsOptions o;
  o.grid_points = 30;
  return o;
}

TEST(WriteStatistics, WritesEveryTableAndIsByteIdenticalOnRerun) {
  const TempDir dir;
  WriteSyntheticRun(dir.path());
  WriteStatistics(dir.path(), SmallGrid());
  const auto first = ReadTree(dir.path() / "results");
  for (const char* expected :
       {"beneficial.csv", "stats/s1_final_performance.csv", "stats/s2_beneficial_mutations.csv",
        "stats/s2_beneficial_mutations_strict.csv", "stats/s3_recovery_scenario1.csv",
        "stats/s4_recovery_scenario2.csv", "stats/s5_recovery_scenario3.csv", "stats/kruskal_wallis.csv",
        "stats/medians.csv", "stats/performance_timeline.csv", "stats/recovery_timeline.csv", "stats/scale.csv",
        "kde/summary.csv", "kde/signature_direct_k1.csv", "kde/signature_supg_k0.25.csv", "kde/signature_ann_k4.csv"})
    EXPECT_TRUE(first.contains(expected)) << expected;
  for (const auto& [name, content] : first) EXPECT_FALSE(name.ends_with(".tmp")) << name;

  // Ten pairs of five encodings, in the paper's order.
  const auto s1 = Lines(first.at("stats/s1_final_performance.csv"));
  ASSERT_EQ(s1.size(), 11u);
  EXPECT_EQ(s1[0], "encoding_a,encoding_b,n_a,n_b,U,p_value,effect_size");
  EXPECT_TRUE(s1[1].starts_with("direct,cpg,4,4,"));
  EXPECT_TRUE(s1[10].starts_with("ann,supg,4,4,"));
  // The synthetic displacements grow with the encoding index: direct < supg in every replicate.
  EXPECT_TRUE(s1[4].starts_with("direct,supg,4,4,0,")) << s1[4];

  // A 30 × 30 grid, rows of constant f1 from -2 up, f2 from 0 to 1.
  const auto grid = Lines(first.at("kde/signature_cpg_k1.csv"));
  ASSERT_EQ(grid.size(), 901u);
  EXPECT_EQ(grid[0], "f2,f1,density");
  EXPECT_EQ(grid[1].substr(0, 5), "0,-2,");
  EXPECT_EQ(grid[30].substr(0, 5), "1,-2,");
  EXPECT_EQ(grid[900].substr(0, 4), "1,1,");

  // 3 intensities × 5 encodings × 4 replicates.
  EXPECT_EQ(Lines(first.at("beneficial.csv")).size(), 61u);
  const auto kw = Lines(first.at("stats/kruskal_wallis.csv"));
  EXPECT_EQ(kw[0], "quantity,H,df,p_value");
  EXPECT_TRUE(kw[1].starts_with("final_displacement,")) << kw[1];
  EXPECT_TRUE(std::any_of(kw.begin(), kw.end(),
                          [](const std::string& l) { return l.starts_with("generations_to_85_scenario2,"); }));

  WriteStatistics(dir.path(), SmallGrid());
  EXPECT_EQ(ReadTree(dir.path() / "results"), first);
}

TEST(WriteStatistics, BeneficialProportionsOfAHandMadeSignature) {
  const TempDir dir;
  WriteText(dir.path() / "results/signature.csv",
            "encoding,replicate,intensity,mutant,parent_displacement,mutant_displacement,f1,f2,"
            "mutant_dead,parent_gait,mutant_gait,genome_unchanged,draws,predicted_unchanged\n"
            "supg,1,1,0,2,1.6,-0.2,0.7,0,00,00,0,1,0.2\n"  // beneficial and strictly
            "supg,1,1,1,2,0.6,-0.7,0.6,0,00,00,0,1,0.2\n"  // beneficial only
            "supg,1,1,2,2,-1,-1.5,0.9,0,00,00,0,1,0.2\n"   // lethal
            "supg,1,1,3,2,1.8,-0.1,0.9,1,00,00,0,1,0.2\n"  // dead
            "supg,1,1,4,2,2.2,0.1,0.4,0,00,00,0,1,0.2\n"   // similar gait
            "direct,0,1,0,2,2,0,0,0,00,00,0,1,0.5\n"
            "direct,0,0.25,0,2,2,0,0.8,0,00,00,0,1,0.8\n");
  WriteStatistics(dir.path(), SmallGrid());
  const auto lines = Lines(ReadText(dir.path() / "results/beneficial.csv"));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "encoding,replicate,intensity,proportion_beneficial,proportion_beneficial_strict,mutants,dead");
  EXPECT_EQ(lines[1], "direct,0,0.25,1,1,1,0");
  EXPECT_EQ(lines[2], "direct,0,1,0,0,1,0");
  EXPECT_EQ(lines[3], "supg,1,1,0.4,0.2,5,1");
  // One point per KDE for direct: degenerate, written anyway.
  EXPECT_TRUE(fs::exists(dir.path() / "results/kde/signature_direct_k0.25.csv"));
  // No evolution or recovery CSVs: their tables are skipped, not failed.
  EXPECT_FALSE(fs::exists(dir.path() / "results/stats/s1_final_performance.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / "results/stats/s3_recovery_scenario1.csv"));
  const std::string medians = ReadText(dir.path() / "results/stats/medians.csv");
  EXPECT_NE(medians.find("beneficial_k1,supg,1,0.4,"), std::string::npos) << medians;
}

TEST(WriteStatistics, UnchangedMutantsAndTheMediansWithoutThem) {
  // Two champions of supg at k = 1: 2 of 5 mutants are clones (genome equal); one more walks like its
  // champion with a changed genome; a REDRAW row records 3 operator calls.
  const TempDir dir;
  WriteText(dir.path() / "results/signature.csv",
            "encoding,replicate,intensity,mutant,parent_displacement,mutant_displacement,f1,f2,"
            "mutant_dead,parent_gait,mutant_gait,genome_unchanged,draws,predicted_unchanged\n"
            "supg,0,1,0,2,2,0,0,0,0f,0f,1,1,0.25\n"  // clone
            "supg,0,1,1,2,2,0,0,0,0f,0f,1,1,0.25\n"  // clone
            "supg,0,1,2,2,2,0,0,0,0f,0f,0,1,0.25\n"  // changed genome, same walk
            "supg,0,1,3,2,1,-0.5,0.75,0,0f,0e,0,1,0.25\n"
            "supg,0,1,4,2,0.5,-0.75,0.5,0,0f,0c,0,1,0.25\n"
            "supg,1,1,0,2,1.5,-0.25,1,0,0f,0a,0,3,0.5\n"
            "supg,1,1,1,2,2,0,0,0,0f,0e,0,1,0.5\n");  // same displacement, other gait: changed
  WriteStatistics(dir.path(), SmallGrid());
  const auto unchanged = Lines(ReadText(dir.path() / "results/stats/unchanged_mutants.csv"));
  ASSERT_EQ(unchanged.size(), 3u);
  EXPECT_EQ(unchanged[0],
            "encoding,replicate,intensity,mutants,genome_unchanged,behaviour_unchanged,predicted_unchanged,draws");
  EXPECT_EQ(unchanged[1], "supg,0,1,5,2,3,0.25,5");
  EXPECT_EQ(unchanged[2], "supg,1,1,2,0,0,0.5,4");
  const auto medians = Lines(ReadText(dir.path() / "results/stats/signature_medians.csv"));
  ASSERT_EQ(medians.size(), 3u);
  EXPECT_EQ(medians[0], "encoding,intensity,subset,n,f1_median,f1_q1,f1_q3,f2_median,f2_q1,f2_q3");
  // All 7: f1 {-0.75,-0.5,-0.25,0,0,0,0}, f2 {0,0,0,0,0.5,0.75,1}; changed 5: f1 {-0.75,-0.5,-0.25,0,0},
  // f2 {0,0,0.5,0.75,1} (linear-interpolation quartiles).
  EXPECT_EQ(medians[1], "supg,1,all,7,0,-0.375,0,0,0,0.625");
  EXPECT_EQ(medians[2], "supg,1,changed,5,-0.25,-0.5,0,0.5,0,0.75");
}

TEST(WriteStatistics, MalformedCsvNamesFileAndLineAndWritesNothing) {
  const TempDir dir;
  WriteSyntheticRun(dir.path(), {.replicates = 2, .generations = 2, .mutants = 3});
  std::string evolution = ReadText(dir.path() / "results/evolution.csv");
  evolution += "supg,0,3,not-a-number,0,0,0,400,0,0,0,0\n";
  WriteText(dir.path() / "results/evolution.csv", evolution);
  const std::size_t bad_line = Lines(evolution).size();
  try {
    WriteStatistics(dir.path(), SmallGrid());
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "results/evolution.csv").string() + ":" + std::to_string(bad_line) +
                                         ": column 'champion_displacement' is not a number: 'not-a-number'");
  }
  EXPECT_FALSE(fs::exists(dir.path() / "results/stats"));
  EXPECT_FALSE(fs::exists(dir.path() / "results/beneficial.csv"));
}

TEST(WriteStatistics, OutputsFollowTheInputsWhenAFileDisappears) {
  const TempDir dir;
  WriteSyntheticRun(dir.path(), {.replicates = 2, .generations = 2, .mutants = 3});
  WriteStatistics(dir.path(), SmallGrid());
  ASSERT_TRUE(fs::exists(dir.path() / "results/stats/s3_recovery_scenario1.csv"));
  fs::remove(dir.path() / "results/recovery_summary.csv");
  fs::remove(dir.path() / "results/signature.csv");
  WriteStatistics(dir.path(), SmallGrid());
  EXPECT_FALSE(fs::exists(dir.path() / "results/stats/s3_recovery_scenario1.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / "results/beneficial.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / "results/kde/signature_supg_k1.csv"));
  EXPECT_TRUE(fs::exists(dir.path() / "results/stats/s1_final_performance.csv"));
  EXPECT_TRUE(fs::exists(dir.path() / "results/stats/recovery_timeline.csv"));
}

TEST(WriteStatistics, EmptyRunDirectoryIsNotAnError) {
  const TempDir dir;
  EXPECT_NO_THROW(WriteStatistics(dir.path()));
}

}  // namespace
}  // namespace evosig::analysis
