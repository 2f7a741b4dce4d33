// make_report.py run for real (a separate Python process) on synthetic run directories.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "master/analysis/statistics_writer.h"
#include "master/report/report_script.h"
#include "tests/support/process.h"
#include "tests/support/synthetic_run.h"

namespace evosig::report {
namespace {

// The synthetic run and its file helpers live with the analysis tests' support.
using analysis::ReadText;
using analysis::TempDir;
using analysis::WriteStatistics;
using analysis::WriteSyntheticRun;
using analysis::WriteText;
using testing::CountIn;

namespace fs = std::filesystem;

// Every figure of protocol §8, by the id make_report.py gives its <figure>.
const char* const kFigureIds[] = {"fig-performance-timeline", "fig-final-performance",   "fig-signature-density",
                                  "fig-beneficial",           "fig-beneficial-strict",   "fig-signature-intensities",
                                  "fig-recovery-timeline",    "fig-recovery-proportion", "fig-recovery-generations",
                                  "fig-champion-gaits",       "fig-genome-size-cpg",     "fig-genome-size-cpg-fb",
                                  "fig-genome-size-ann",      "fig-genome-size-supg"};

// Runs the script directly (no RunReport) with extra interpreter flags; returns the exit status.
int RunScript(const std::string& python_flags, const fs::path& run_dir) {
  const std::string command = std::string(EVOSIG_TEST_PYTHON) + " " + python_flags + " " + EVOSIG_TEST_REPORT_SCRIPT +
                              " " + run_dir.string() + " 2>/dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("EVOSIG_REPORT_SCRIPT", EVOSIG_TEST_REPORT_SCRIPT, 1); }
};

TEST_F(ReportTest, FullRunHasEveryFigureTableAndTheHeadlineComparison) {
  const TempDir dir;
  WriteSyntheticRun(dir.path(), {.replicates = 3, .generations = 5, .mutants = 15});
  ASSERT_EQ(RunReport(dir.path(), EVOSIG_TEST_PYTHON), 0);
  const std::string html = ReadText(dir.path() / "report/index.html");
  for (const char* id : kFigureIds) {
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
    EXPECT_TRUE(fs::exists(dir.path() / "report/figures" / (std::string(id) + ".svg"))) << id;
  }
  EXPECT_EQ(CountIn(html, "<img "), std::size(kFigureIds));
  EXPECT_EQ(CountIn(html, "src=\"data:image/png;base64,"), std::size(kFigureIds));
  for (const char* table : {"Table S1", "Table S2", "Table S3", "Table S4", "Table S5", "Kruskal", "Medians"})
    EXPECT_NE(html.find(table), std::string::npos) << table;
  // The config verbatim (escaped), the paper's numbers beside the run's.
  EXPECT_NE(html.find("name: &quot;synthetic &lt;test&gt; &amp; co&quot;"), std::string::npos);
  EXPECT_NE(html.find("1.92 ± 0.19"), std::string::npos);
  EXPECT_NE(html.find("78.9 %"), std::string::npos);
  EXPECT_NE(html.find("matplotlib"), std::string::npos);
  EXPECT_EQ(html.find("Traceback"), std::string::npos);
  // The answer first: the headline table is the page's first table, the verbatim config a collapsed
  // block after every result; the unchanged mutants with their predicted share.
  EXPECT_EQ(html.find("<table"), html.find("<table class=\"headline\">"));
  EXPECT_LT(html.find("class=\"readings\""), html.find("<h2>2."));
  for (const char* reading :
       {"<b>Final displacement</b>: ", "<b>Clones</b>: ", "<b>Recovery, scenario 3</b>: ", "Kruskal–Wallis p = "})
    EXPECT_NE(html.find(reading), std::string::npos) << reading;
  EXPECT_GT(html.find("<details class=\"config\">"), html.find("<h2>9."));
  EXPECT_NE(html.find("Unchanged mutants (clones of their champion)"), std::string::npos);
  EXPECT_NE(html.find("(predicted 40 %)"), std::string::npos);  // Direct at k = 1 (synthetic: 0.4 / k / (1 + e))
  // No traces were given: the replay section says so. The density heat map is a raster in its SVG.
  EXPECT_NE(html.find("No 3-D replays"), std::string::npos);
  EXPECT_NE(ReadText(dir.path() / "report/figures/fig-signature-density.svg").find("<image"), std::string::npos);
}

TEST_F(ReportTest, WithoutMatplotlibEveryTableIsStillWritten) {
  const TempDir dir;
  WriteSyntheticRun(dir.path(), {.replicates = 3, .generations = 3, .mutants = 5});
  WriteStatistics(dir.path());
  // -S: no site-packages, so neither numpy nor matplotlib can be imported.
  EXPECT_EQ(RunScript("-S", dir.path()), kReportWithoutFigures);
  const std::string html = ReadText(dir.path() / "report/index.html");
  EXPECT_EQ(CountIn(html, "<img "), 0u);
  EXPECT_NE(html.find("Figures skipped"), std::string::npos);
  for (const char* table : {"Table S1", "Table S2", "Table S5", "Kruskal", "1.79 ± 0.08"})
    EXPECT_NE(html.find(table), std::string::npos) << table;
}

TEST_F(ReportTest, MissingStagesAreNotedNotFatal) {
  const TempDir dir;
  WriteSyntheticRun(dir.path(), {.replicates = 2, .generations = 3, .mutants = 3, .champions = false});
  fs::remove(dir.path() / "results/signature.csv");
  fs::remove(dir.path() / "results/recovery.csv");
  fs::remove(dir.path() / "results/recovery_summary.csv");
  fs::remove(dir.path() / "config.textproto");
  ASSERT_EQ(RunReport(dir.path(), EVOSIG_TEST_PYTHON), 0);
  const std::string html = ReadText(dir.path() / "report/index.html");
  EXPECT_EQ(CountIn(html, "<img "), 6u);  // the performance timeline, box plot and 4 genome-size figures
  EXPECT_NE(html.find("id=\"fig-final-performance\""), std::string::npos);
  EXPECT_GE(CountIn(html, "class=\"missing\""), 5u);
  EXPECT_EQ(html.find("Traceback"), std::string::npos);
}

TEST_F(ReportTest, MissingInterpreterOrMalformedCsvFails) {
  const TempDir dir;
  WriteSyntheticRun(dir.path(), {.replicates = 2, .generations = 1, .mutants = 2});
  EXPECT_EQ(RunReport(dir.path(), "/nonexistent/python3"), 1);
  WriteText(dir.path() / "results/recovery_summary.csv",
            "encoding,replicate,scenario,generations_to_85,final_proportion\nsupg,0,1,12\n");
  EXPECT_EQ(RunReport(dir.path(), EVOSIG_TEST_PYTHON), 1);
  EXPECT_FALSE(fs::exists(dir.path() / "report/index.html"));
}

}  // namespace
}  // namespace evosig::report
