// Seeing a run through the real binaries: `replay` of each kind reproduces its stored row and result
// bit for bit, `worker eval --trace` writes the same trace format with diagnostics on stderr only, the
// report plays every champion in headless Chromium, and `status` (and a partial report) on a running,
// a stopped and a killed master.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "common/util/proto_io.h"
#include "proto/evaluation.pb.h"
#include "tests/support/run_command.h"
#include "tests/support/smoke_run.h"

namespace evosig {
namespace {

using namespace evosig::testing;
namespace fs = std::filesystem;

std::string FirstLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

std::size_t Lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

class ReplayTest : public ::testing::Test {
 protected:
  // One smoke run with its report (the end of `run` traces the replays and writes the page).
  static void SetUpTestSuite() {
    dir_ = new fs::path(FreshRunDir("replay"));
    fs::create_directories(*dir_);
    std::vector<std::string> argv = MasterRun(*dir_, 2);
    argv.pop_back();  // --no-report
    Process master(argv, (*dir_ / "master.out").string());
    ASSERT_EQ(master.Wait(std::chrono::seconds(300)), 0) << ReadFile(*dir_ / "master.out");
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path* dir_;

  static SeparateOutput Replay(const std::string& what, const std::string& extra = "") {
    return RunCommandSeparately(kMaster + " replay " + dir_->string() + " " + what + " " + extra);
  }
};
fs::path* ReplayTest::dir_ = nullptr;

TEST_F(ReplayTest, EveryChampionReproducesItsRowAndResultWithAFullTrace) {
  for (const char* encoding : {"direct", "cpg", "cpg-fb", "ann", "supg"}) {
    const auto r = Replay(std::string(encoding) + "/0");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("identical to the stored row"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(".result.json): identical"), std::string::npos) << r.out;
  }
  // The trace: a header and one row per control step (5 s / 15 ms), every body, joint and contact.
  const fs::path trace = *dir_ / "replays" / "supg_r00.trace.csv";
  EXPECT_EQ(Lines(trace), 1u + 334u);
  const std::string header = FirstLine(trace);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 1 + 18 + 18 + 7 + 6 + 18 * 7 - 1) << header;
  EXPECT_NE(header.find("leg5_tibia_qz"), std::string::npos);
  const auto replayed = util::ReadJsonFile<v1::EvaluationResult>((*dir_ / "replays" / "supg_r00.result.json").string());
  const auto stored =
      util::ReadJsonFile<v1::EvaluationResult>((*dir_ / "results/champions/supg_r00.result.json").string());
  EXPECT_EQ(replayed.forward_displacement(), stored.forward_displacement());
  EXPECT_EQ(replayed.contacts(), stored.contacts());
  EXPECT_NE(stored.seed(), 0u) << "a stored result names the seed of its task";
}

TEST_F(ReplayTest, SignatureMutantsAreRegeneratedAndReproduceTheirRows) {
  // Every intensity, first and last mutant (the smoke preset: k = 0.25, 1, 4; 4 mutants).
  for (const char* k : {"0.25", "1", "4"})
    for (const char* m : {"0", "3"}) {
      const std::string what = std::string("ann/r00/k=") + k + "/" + m;
      const auto r = Replay(what);
      ASSERT_EQ(r.exit_code, 0) << what << "\n" << r.out << r.err;
      EXPECT_NE(r.out.find("identical to the stored row"), std::string::npos) << r.out;
    }
  EXPECT_EQ(Replay("ann/0/k=2/0").exit_code, 2);  // no such intensity
  EXPECT_EQ(Replay("ann/0/k=1/4").exit_code, 2);  // no such mutant
}

TEST_F(ReplayTest, RecoveryIndividualsReproduceTheLastRowOfTheirScenario) {
  int replayed = 0;
  for (const auto& entry : fs::directory_iterator(*dir_ / "results" / "recovery")) {
    // NAME_rRR_sS.best.genome.json -> NAME/RR/scenario=S/best
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, std::regex(R"((.+)_r(\d+)_s(\d+)\.best\.genome\.json)"))) continue;
    const std::string what = m[1].str() + "/" + m[2].str() + "/scenario=" + m[3].str() + "/best";
    const auto r = Replay(what);
    ASSERT_EQ(r.exit_code, 0) << what << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("identical to the stored row"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(".best.result.json): identical"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("removed"), std::string::npos) << r.out;
    ++replayed;
  }
  EXPECT_GT(replayed, 0) << "no recovery scenario of the smoke run recovered an individual";
}

TEST_F(ReplayTest, AGenomeFileAndBadTargets) {
  const auto r = Replay((*dir_ / "results/champions/cpg_r00.genome.json").string(), "--damage 1,4 --seed 7");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("legs 1,4 removed"), std::string::npos) << r.out;
  for (const char* bad : {"walrus/0", "supg/x", "supg/9", "supg/0/scenario=9/best", "supg/0/q=1/2"}) {
    const auto b = Replay(bad);
    EXPECT_EQ(b.exit_code, 2) << bad;
    EXPECT_FALSE(b.err.empty()) << bad;
  }
}

TEST_F(ReplayTest, AChangedRowIsReportedAsDifferent) {
  const fs::path copy = FreshRunDir("replay_tampered");
  fs::copy(*dir_, copy, fs::copy_options::recursive);
  const fs::path row = copy / "results/parts/champion_direct_r00.csv";
  std::string text = ReadFile(row);
  const auto comma = text.find(',', text.find(',') + 1);  // the displacement follows the second comma
  text.insert(comma + 1, "1");
  std::ofstream(row, std::ios::trunc) << text;
  const auto r = RunCommandSeparately(kMaster + " replay " + copy.string() + " direct/0");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("differs"), std::string::npos) << r.err;
  fs::remove_all(copy);
}

TEST_F(ReplayTest, WorkerEvalWritesTheSameTraceAndKeepsDiagnosticsOnStderr) {
  const fs::path trace = fs::path(::testing::TempDir()) / "observe_eval_trace.csv";
  const auto r =
      RunCommandSeparately(kWorker + " eval --genome " + (*dir_ / "results/champions/supg_r00.genome.json").string() +
                           " --trace " + trace.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  v1::EvaluationResult result;
  util::ParseJson(r.out, result, "stdout");  // nothing but the JSON result on stdout
  EXPECT_EQ(FirstLine(trace), FirstLine(*dir_ / "replays" / "supg_r00.trace.csv"));
  EXPECT_EQ(Lines(trace), 335u);

  const fs::path bad = fs::path(::testing::TempDir()) / "observe_bad_genome.json";
  std::ofstream(bad) << "{\"encoding\": \"ENCODING_DIRECT\", \"direct_genes\": [0.1]}";
  const auto e = RunCommandSeparately(kWorker + " eval --genome " + bad.string());
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_EQ(e.out, "") << "errors must not reach stdout";
  EXPECT_NE(e.err.find("needs 23 genes"), std::string::npos) << e.err;
  const auto m = RunCommandSeparately(kMaster + " replay " + dir_->string() + " walrus/0");
  EXPECT_EQ(m.out, "");
  EXPECT_NE(m.err.find("unknown encoding"), std::string::npos) << m.err;
}

TEST_F(ReplayTest, TheReportPlaysEveryChampionInHeadlessChromium) {
  const fs::path page = *dir_ / "report" / "index.html";
  ASSERT_TRUE(fs::exists(page));
  const std::string html = ReadFile(page);
  EXPECT_EQ(html.find("Partial report"), std::string::npos);
  EXPECT_FALSE(fs::exists(*dir_ / "report" / "traces")) << "the traces are removed once the page holds them";
  const fs::path shot = fs::path(::testing::TempDir()) / "evosig_replay_t2.5.png";
  const auto r = RunCommand(std::string("/usr/bin/python3 ") + EVOSIG_SOURCE_DIR + "/tests/browser/check_report.py " +
                            page.string() + " " + shot.string() + " --players 5");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("5 players, 5 rendered"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(shot));
}

// The status of a master: while it runs (with a partial report), after SIGTERM, after SIGKILL.
TEST(StatusTest, RunningStoppedAndKilled) {
  const fs::path dir = FreshRunDir("status");
  fs::create_directories(dir);
  const auto status = [&] { return RunCommandSeparately(kMaster + " status " + dir.string()); };
  {
    Process master(MasterRun(dir, 1), (dir / "master.out").string());
    // Running: wait for the first status with a worker and some evaluations done.
    SeparateOutput s{};
    for (int i = 0; i < 3000; ++i) {
      if (WaitForFile(dir / "status.json", std::chrono::milliseconds(100))) {
        s = status();
        if (s.out.find("workers:     1") != std::string::npos && s.out.find("evaluations: 0 ") == std::string::npos)
          break;
      }
      ASSERT_EQ(master.Wait(std::chrono::milliseconds(10)), -1) << "the master ended before it was observed";
    }
    EXPECT_EQ(s.exit_code, 0) << s.out << s.err;
    EXPECT_NE(s.out.find("state:       running"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("evolution  supg"), std::string::npos) << s.out;
    // Its runs are counted as started (each job's encoding and stage found): the row says how far they are.
    const auto row = s.out.find("evolution  supg");
    EXPECT_NE(s.out.substr(row, s.out.find('\n', row) - row).find("  gen "), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("in flight"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("checkpoint:  #"), std::string::npos) << s.out;
    // A report while it runs: from the rows so far, labelled partial.
    const auto report = RunCommandSeparately(kMaster + " report " + dir.string());
    EXPECT_EQ(report.exit_code, 0) << report.err;
    EXPECT_NE(ReadFile(dir / "report/index.html").find("Partial report"), std::string::npos);
    master.Signal(SIGTERM);
    ASSERT_EQ(master.Wait(std::chrono::seconds(60)), 0);
  }
  auto s = status();
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_NE(s.out.find("stopped (resumable)"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("evosig-master resume"), std::string::npos) << s.out;
  {
    Process master({kMaster, "resume", dir.string(), "--local-workers", "1", "--no-report"},
                   (dir / "master.out").string());
    // Running again, and far enough for a champion (the partial report then plays it). Its part row is
    // the last of the champion's three files to be written (genome, result, row), so wait for that.
    const fs::path champion_row = dir / "results/parts/champion_direct_r00.csv";
    const auto champion_written = [&] {
      const std::string row = fs::exists(champion_row) ? ReadFile(champion_row) : "";
      return !row.empty() && row.back() == '\n';
    };
    for (int i = 0; i < 6000 && (status().exit_code != 0 || !champion_written()); ++i)
      ASSERT_EQ(master.Wait(std::chrono::milliseconds(20)), -1) << "the resumed master ended before it was observed";
    master.Signal(SIGKILL);
    master.Wait(std::chrono::seconds(10));
  }
  s = status();
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_NE(s.out.find("NOT RUNNING"), std::string::npos) << s.out;
  // What exact reuse saved shows too: the first champion's evolution reused parents' results.
  const auto reused_at = s.out.find(" reused (");
  ASSERT_NE(reused_at, std::string::npos) << s.out;
  const auto count_at = s.out.rfind(' ', reused_at - 1) + 1;
  EXPECT_GT(std::stoull(s.out.substr(count_at, reused_at - count_at)), 0u) << s.out;
  const auto report = RunCommandSeparately(kMaster + " report " + dir.string());
  EXPECT_EQ(report.exit_code, 0) << report.err;
  const std::string page = ReadFile(dir / "report/index.html");
  EXPECT_NE(page.find("Partial report"), std::string::npos);
  EXPECT_NE(page.find("data-replay=\"direct_r00\""), std::string::npos) << "the champion so far is played";
}

}  // namespace
}  // namespace evosig
