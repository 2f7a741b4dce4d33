// The surrogate evaluation through the real binaries: it never mixes with physics (a surrogate
// worker is refused by a physics run, and the reverse), and a smoke run with surrogate workers
// finishes with the surrogate recorded everywhere: config, status, usage, results, report.
#include <gtest/gtest.h>

#include <regex>

#include "tests/support/run_command.h"
#include "tests/support/smoke_run.h"

namespace evosig {
namespace {

using namespace evosig::testing;
namespace fs = std::filesystem;

// A master with no local workers, and one worker of the other kind against it: refused, exit 3.
void ExpectRefused(bool surrogate_run) {
  const auto dir = FreshRunDir(surrogate_run ? "surrogate_refuses" : "physics_refuses");
  fs::create_directories(dir);
  auto argv = MasterRun(dir, 0);
  if (surrogate_run) argv.push_back("--surrogate");
  Process master(argv, (dir.string() + ".master.out"));
  ASSERT_TRUE(WaitForFile(dir / "master.endpoint", std::chrono::seconds(30)));
  auto worker_argv = WorkerFor(dir);
  if (!surrogate_run) worker_argv.push_back("--surrogate");
  const auto worker_log = dir.string() + ".worker.out";
  Process worker(worker_argv, worker_log);
  EXPECT_EQ(worker.Wait(std::chrono::seconds(60)), 3) << ReadFile(worker_log);
  const std::string expected = surrogate_run ? "only workers started with --surrogate join it"
                                             : "a surrogate worker (--surrogate) cannot join a physics run";
  EXPECT_NE(ReadFile(worker_log).find(expected), std::string::npos) << ReadFile(worker_log);
  EXPECT_NE(ReadFile(dir / "log" / "master.log").find(expected), std::string::npos);
  master.Signal(SIGTERM);
  EXPECT_EQ(master.Wait(std::chrono::seconds(60)), 0);
  // Nothing was evaluated by the refused worker.
  const std::string usage = ReadFile(dir / "usage.textproto");
  EXPECT_EQ(usage.find("evaluations_done"), std::string::npos) << usage;
}

TEST(SurrogateTest, APhysicsRunRefusesASurrogateWorker) { ExpectRefused(false); }

TEST(SurrogateTest, ASurrogateRunRefusesAPhysicsWorker) { ExpectRefused(true); }

TEST(SurrogateTest, ASmokeRunWithSurrogateWorkersFinishesAndSaysSurrogateEverywhere) {
  const auto dir = FreshRunDir("surrogate_smoke");
  fs::create_directories(dir);
  auto argv = MasterRun(dir, 2);
  argv.pop_back();  // --no-report: the report is part of what is checked
  argv.push_back("--surrogate");
  const auto out = dir.string() + ".master.out";
  Process master(argv, out);
  ASSERT_EQ(master.Wait(std::chrono::seconds(300)), 0) << ReadFile(out);

  EXPECT_NE(ReadFile(dir / "config.textproto").find("surrogate: true"), std::string::npos);
  EXPECT_NE(ReadFile(dir / "usage.textproto").find("surrogate: true"), std::string::npos);
  EXPECT_TRUE(std::regex_search(ReadFile(dir / "status.json"), std::regex("\"surrogate\":\\s*true")))
      << ReadFile(dir / "status.json");
  EXPECT_NE(ReadFile(dir / "results" / "SURROGATE.txt").find("SURROGATE"), std::string::npos);
  const auto status = RunCommandSeparately(kMaster + " status " + dir.string());
  EXPECT_NE(status.out.find("SURROGATE"), std::string::npos) << status.out;
  for (const char* table : {"evolution.csv", "champions.csv", "signature.csv", "recovery.csv"})
    EXPECT_TRUE(fs::exists(dir / "results" / table)) << table;
  // The local workers were surrogate workers, and said so.
  EXPECT_NE(ReadFile(dir / "log" / "worker-0.log").find("SURROGATE evaluation"), std::string::npos);

  // The report: SURROGATE in the title, a banner, and on every figure (stamp and caption).
  const std::string page = ReadFile(dir / "report" / "index.html");
  ASSERT_FALSE(page.empty());
  EXPECT_NE(page.find("<title>SURROGATE"), std::string::npos);
  EXPECT_NE(page.find("<h1>SURROGATE"), std::string::npos);
  const std::size_t figures = CountIn(page, "<figure id=\"fig-");
  EXPECT_GE(figures, 5u);
  EXPECT_EQ(CountIn(page, "<figcaption>SURROGATE: "), figures);
  std::size_t stamped = 0, svgs = 0;
  for (const auto& e : fs::directory_iterator(dir / "report" / "figures")) {
    ++svgs;
    stamped += ReadFile(e.path()).find("id=\"surrogate-stamp\"") != std::string::npos;
  }
  EXPECT_EQ(svgs, figures);
  EXPECT_EQ(stamped, svgs);
  // Its replays re-evaluated every champion with the surrogate, and each matched its stored row.
  const std::string log = ReadFile(dir / "log" / "master.log");
  EXPECT_EQ(log.find("differs from the stored row"), std::string::npos);
  std::smatch traced;
  ASSERT_TRUE(std::regex_search(log, traced, std::regex("report: (\\d+) replays traced")));
  EXPECT_GE(std::stoi(traced[1]), 5);
  const auto replay = RunCommandSeparately(kMaster + " replay " + dir.string() + " supg/0");
  EXPECT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  EXPECT_NE(replay.out.find("SURROGATE"), std::string::npos) << replay.out;
}

}  // namespace
}  // namespace evosig
