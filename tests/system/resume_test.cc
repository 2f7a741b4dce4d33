// Bit-exact resume through the real binaries: SIGKILL at random moments, SIGTERM with another
// worker count, SIGKILL in the middle of a checkpoint write, corrupt and foreign checkpoints.
#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <random>
#include <sstream>

#include "common/util/proto_io.h"
#include "master/checkpoint/checkpoint_file.h"
#include "proto/usage.pb.h"
#include "tests/support/smoke_run.h"

namespace evosig {
namespace {

using namespace evosig::testing;
using Tree = std::vector<std::pair<std::string, std::string>>;

std::vector<std::string> Resume(const std::filesystem::path& dir, int workers) {
  return {kMaster, "resume", dir.string(), "--local-workers", std::to_string(workers), "--no-report"};
}

class ResumeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { reference_ = new Tree(RunSmoke("resume_reference", 2)); }
  static void TearDownTestSuite() { delete reference_; }
  static void ExpectSameResults(const std::filesystem::path& dir) {
    const Tree actual = TreeContents(dir / "results");
    ASSERT_EQ(actual.size(), reference_->size());
    for (std::size_t i = 0; i < actual.size(); ++i) {
      EXPECT_EQ(actual[i].first, (*reference_)[i].first);
      EXPECT_TRUE(actual[i].second == (*reference_)[i].second) << "differs: " << actual[i].first;
    }
    // However often it was interrupted, the run reused and evaluated exactly what the reference did.
    const v1::RunUsage usage = UsageOf(dir), reference = UsageOf(RunDirFor("resume_reference"));
    EXPECT_EQ(usage.evaluations_done(), reference.evaluations_done());
    EXPECT_EQ(usage.evaluations_reused(), reference.evaluations_reused());
    EXPECT_GT(reference.evaluations_reused(), 0u);
    ASSERT_EQ(usage.tallies_size(), reference.tallies_size());
    for (int i = 0; i < usage.tallies_size(); ++i)
      EXPECT_EQ(usage.tallies(i).DebugString(), reference.tallies(i).DebugString());
  }
  static v1::RunUsage UsageOf(const std::filesystem::path& dir) {
    v1::RunUsage usage;
    EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(ReadFile(dir / "usage.textproto"), &usage)) << dir;
    return usage;
  }
  static Tree* reference_;
};
Tree* ResumeTest::reference_ = nullptr;

// The sequence number of the newest checkpoint file in DIR/checkpoint (-1 when there is none).
long long NewestCheckpoint(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir / "checkpoint")) return -1;
  const auto files = checkpoint::CheckpointFiles(dir / "checkpoint");
  return files.empty() ? -1 : static_cast<long long>(files.back().first);
}

// The evaluations the newest complete checkpoint holds (0 before there is one).
std::uint64_t EvaluationsInNewest(const std::filesystem::path& dir) {
  try {
    return checkpoint::LoadNewestCheckpoint(dir / "checkpoint").evaluations_done();
  } catch (const std::exception&) {
    return 0;
  }
}

// Until the running master has written a second checkpoint (the first is taken at the start, so
// the second holds finished work); false if it exited or a generous bound passed.
bool WaitForWork(const std::filesystem::path& dir, Process& master) {
  return WaitUntil([&] { return NewestCheckpoint(dir) >= 1 || master.Wait(std::chrono::milliseconds(0)) != -1; },
                   std::chrono::seconds(120)) &&
         master.Wait(std::chrono::milliseconds(0)) == -1;
}

// Until the master is serving (its rendezvous file is written after its signal handlers are set).
bool WaitForStart(const std::filesystem::path& dir, Process& master) {
  return WaitForFile(dir / "master.endpoint", std::chrono::seconds(60)) &&
         master.Wait(std::chrono::milliseconds(0)) == -1;
}

TEST_F(ResumeTest, RepeatedSigkillAtRandomMomentsGivesIdenticalResults) {
  // Kills wait for events, not for times: each start (or resume) writes a checkpoint at once, so a
  // kill comes only after a second new one that holds more evaluations than the attempt started
  // with (some work is then safe), plus a random moment of up to a second so it lands anywhere in
  // the work between checkpoints. However slow the machine, every attempt makes progress. How much
  // it makes depends on the machine's speed, so the kills are counted, not the attempts: after
  // kMaxKills the last resume is left to finish (a busy CI machine once needed 99 attempts).
  constexpr int kMaxKills = 12;
  const auto dir = FreshRunDir("sigkill");
  std::filesystem::create_directories(dir);
  std::mt19937 moments(2026);
  int kills = 0;
  int code = -1;
  for (int attempt = 0; code != 0; ++attempt) {
    const long long before = NewestCheckpoint(dir);
    const std::uint64_t done_before = EvaluationsInNewest(dir);
    Process master(attempt == 0 ? MasterRun(dir, 2) : Resume(dir, 2), (dir / "master.out").string());
    if (kills == kMaxKills) {
      code = master.Wait(std::chrono::seconds(900));
      break;
    }
    // A checkpoint written by time may hold no new work on a slow machine: wait for one that does.
    while ((code = master.Wait(std::chrono::milliseconds(20))) == -1 &&
           (NewestCheckpoint(dir) < before + 2 || EvaluationsInNewest(dir) <= done_before)) {
    }
    if (code == -1) code = master.Wait(std::chrono::milliseconds(moments() % 1000));
    if (code == -1) {
      master.Signal(SIGKILL);
      master.Wait(std::chrono::seconds(10));
      ++kills;
    }
  }
  ASSERT_EQ(code, 0) << ReadFile(dir / "master.out");
  EXPECT_GE(kills, 2) << "the run finished before it could be interrupted";
  ExpectSameResults(dir);
}

TEST_F(ResumeTest, SigtermCheckpointsAndExitsZeroThenResumesWithAnotherWorkerCount) {
  const auto dir = FreshRunDir("sigterm");
  std::filesystem::create_directories(dir);
  {
    Process master(MasterRun(dir, 2), (dir / "master.out").string());
    ASSERT_TRUE(WaitForWork(dir, master));
    const auto signalled = std::chrono::steady_clock::now();
    master.Signal(SIGTERM);
    EXPECT_EQ(master.Wait(std::chrono::seconds(30)), 0);
    // "Within seconds" (a loaded CI machine is allowed a generous few).
    EXPECT_LT(std::chrono::steady_clock::now() - signalled, std::chrono::seconds(20));
  }
  EXPECT_NE(ReadFile(dir / "log" / "master.log").find("stopped by a signal after a checkpoint"), std::string::npos);
  Process resumed(Resume(dir, 1), (dir / "master.out").string());
  ASSERT_EQ(resumed.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir / "master.out");
  ExpectSameResults(dir);
}

// A master stopped by a signal tells its workers a resume follows: their backoff starts again from
// one second (it had reached 32 s while a replaced Kubernetes master pod came back on a busy machine,
// and a short resumed run finished before they rejoined), and they rejoin the resumed master.
TEST_F(ResumeTest, WorkersToldOfARestartStartTheirBackoffAgainAndRejoinTheResumedMaster) {
  const auto dir = FreshRunDir("restart");
  std::filesystem::create_directories(dir);
  const auto worker_out = dir.parent_path() / (dir.filename().string() + "-worker.out");
  std::string endpoint;
  std::unique_ptr<Process> worker;
  {
    Process master(MasterRun(dir, 0), (dir / "master.out").string());
    ASSERT_TRUE(WaitForStart(dir, master));
    endpoint = EndpointOf(dir);
    worker = std::make_unique<Process>(std::vector<std::string>{kWorker, "--connect", endpoint, "--max-silence", "600"},
                                       worker_out.string());
    ASSERT_TRUE(WaitForWork(dir, master));
    master.Signal(SIGTERM);
    ASSERT_EQ(master.Wait(std::chrono::seconds(30)), 0) << ReadFile(dir / "master.out");
  }
  // Events: the notice, then two attempts while no master is there.
  const auto attempts_after_notice = [&] {
    const std::string out = ReadFile(worker_out);
    const auto notice = out.find("the master is restarting");
    if (notice == std::string::npos) return std::vector<std::string>{};
    std::vector<std::string> waits;
    const std::string marker = "reconnecting (next attempt in ";
    for (auto at = out.find(marker, notice); at != std::string::npos; at = out.find(marker, at + 1))
      waits.push_back(out.substr(at + marker.size(), out.find(')', at) - at - marker.size()));
    return waits;
  };
  ASSERT_TRUE(WaitUntil([&] { return attempts_after_notice().size() >= 2; }, std::chrono::seconds(120)))
      << ReadFile(worker_out);
  const auto waits = attempts_after_notice();
  EXPECT_EQ(waits[0], "1000 ms") << ReadFile(worker_out);
  EXPECT_EQ(waits[1], "2000 ms") << ReadFile(worker_out);

  std::vector<std::string> resume = Resume(dir, 0);
  resume.insert(resume.end(), {"--bind", endpoint});
  Process resumed(resume, (dir / "master.out").string());
  ASSERT_EQ(resumed.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir / "master.out");
  EXPECT_EQ(worker->Wait(std::chrono::seconds(60)), 0) << ReadFile(worker_out);
  EXPECT_NE(ReadFile(worker_out).find("the master asked this worker to stop"), std::string::npos)
      << ReadFile(worker_out);
  ExpectSameResults(dir);
}

TEST_F(ResumeTest, SigkillDuringACheckpointWriteResumesFromThePreviousOne) {
  const auto dir = FreshRunDir("midwrite");
  std::filesystem::create_directories(dir);
  // Every checkpoint write pauses 30 s between its durable temporary file and the rename.
  setenv("EVOSIG_TEST_CHECKPOINT_PAUSE", "30", 1);
  Process master(MasterRun(dir, 2), (dir / "master.out").string());
  unsetenv("EVOSIG_TEST_CHECKPOINT_PAUSE");
  ASSERT_TRUE(WaitForFile(dir / "checkpoint" / "paused", std::chrono::seconds(30)));
  // The very first checkpoint (taken at the start) is the one paused: kill it mid-write.
  master.Signal(SIGKILL);
  master.Wait(std::chrono::seconds(10));
  bool temporary = false;
  for (const auto& e : std::filesystem::directory_iterator(dir / "checkpoint"))
    temporary |= e.path().string().ends_with(".pb.tmp");
  EXPECT_TRUE(temporary) << "the kill did not land between write and rename";
  // No complete checkpoint exists yet, so resume must say so clearly...
  Process refused(Resume(dir, 2), (dir / "refused.out").string());
  EXPECT_EQ(refused.Wait(std::chrono::seconds(20)), 2);
  EXPECT_NE(ReadFile(dir / "refused.out").find("no checkpoint in"), std::string::npos) << ReadFile(dir / "refused.out");
  // ...and a run that got further before a kill mid-write resumes from its last complete one.
  const auto dir2 = FreshRunDir("midwrite2");
  std::filesystem::create_directories(dir2);
  {
    Process first(MasterRun(dir2, 2), (dir2 / "master.out").string());
    ASSERT_TRUE(WaitForWork(dir2, first));
    first.Signal(SIGKILL);
    first.Wait(std::chrono::seconds(10));
  }
  setenv("EVOSIG_TEST_CHECKPOINT_PAUSE", "30", 1);
  Process second(Resume(dir2, 2), (dir2 / "master.out").string());
  unsetenv("EVOSIG_TEST_CHECKPOINT_PAUSE");
  ASSERT_TRUE(WaitForFile(dir2 / "checkpoint" / "paused", std::chrono::seconds(30)));
  second.Signal(SIGKILL);
  second.Wait(std::chrono::seconds(10));
  Process third(Resume(dir2, 2), (dir2 / "master.out").string());
  ASSERT_EQ(third.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir2 / "master.out");
  ExpectSameResults(dir2);
}

TEST_F(ResumeTest, CorruptNewestCheckpointIsReportedAndThePreviousUsed) {
  const auto dir = FreshRunDir("corrupt");
  std::filesystem::create_directories(dir);
  {
    Process master(MasterRun(dir, 2), (dir / "master.out").string());
    ASSERT_TRUE(WaitForWork(dir, master));  // two checkpoints: the newest can be spoiled
    master.Signal(SIGKILL);
    master.Wait(std::chrono::seconds(10));
  }
  std::filesystem::path newest;
  for (const auto& e : std::filesystem::directory_iterator(dir / "checkpoint"))
    if (e.path().extension() == ".pb" && e.path() > newest) newest = e.path();
  ASSERT_FALSE(newest.empty());
  std::filesystem::resize_file(newest, std::filesystem::file_size(newest) / 2);  // truncated
  Process resumed(Resume(dir, 2), (dir / "master.out").string());
  ASSERT_EQ(resumed.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir / "master.out");
  EXPECT_NE(ReadFile(dir / "log" / "master.log").find("trying the previous checkpoint"), std::string::npos);
  ExpectSameResults(dir);
}

TEST_F(ResumeTest, ForeignInputsGiveClearErrors) {
  // A missing directory.
  Process missing(Resume(FreshRunDir("nowhere"), 1),
                  (std::filesystem::path(::testing::TempDir()) / "nowhere.out").string());
  EXPECT_EQ(missing.Wait(std::chrono::seconds(20)), 2);
  EXPECT_NE(ReadFile(std::filesystem::path(::testing::TempDir()) / "nowhere.out").find("no run directory"),
            std::string::npos);

  // A checkpoint written by a newer format.
  const auto dir = FreshRunDir("newer");
  std::filesystem::create_directories(dir);
  {
    Process master(MasterRun(dir, 1), (dir / "master.out").string());
    ASSERT_TRUE(WaitForStart(dir, master));
    master.Signal(SIGTERM);
    ASSERT_EQ(master.Wait(std::chrono::seconds(30)), 0);  // a bound for loaded machines
  }
  std::filesystem::path newest;
  for (const auto& e : std::filesystem::directory_iterator(dir / "checkpoint"))
    if (e.path().extension() == ".pb" && e.path() > newest) newest = e.path();
  std::string bytes = ReadFile(newest);
  const std::uint32_t newer = checkpoint::kCheckpointFormatVersion + 1;
  std::memcpy(bytes.data() + 8, &newer, sizeof newer);
  std::ofstream(newest, std::ios::binary | std::ios::trunc) << bytes;
  Process refused(Resume(dir, 1), (dir / "refused.out").string());
  EXPECT_EQ(refused.Wait(std::chrono::seconds(20)), 2);
  EXPECT_NE(ReadFile(dir / "refused.out").find("newer than this evosig"), std::string::npos)
      << ReadFile(dir / "refused.out");

  // `run` on a directory that holds a run.
  Process again(MasterRun(dir, 1), (dir / "again.out").string());
  EXPECT_EQ(again.Wait(std::chrono::seconds(20)), 2);
  EXPECT_NE(ReadFile(dir / "again.out").find("use `evosig-master resume"), std::string::npos);
}

TEST_F(ResumeTest, ChangedConfigIsRefusedUnlessTheChangeIsSafe) {
  const auto dir = FreshRunDir("changed");
  std::filesystem::create_directories(dir);
  {
    Process master(MasterRun(dir, 2), (dir / "master.out").string());
    ASSERT_TRUE(WaitForStart(dir, master));
    master.Signal(SIGTERM);
    ASSERT_EQ(master.Wait(std::chrono::seconds(30)), 0);  // a bound for loaded machines
  }
  const auto unsafe = dir / "unsafe.textproto";
  std::ofstream(unsafe) << "preset: \"smoke\"\nseed: 99\n";
  std::vector<std::string> args = Resume(dir, 2);
  args.push_back("--config");
  args.push_back(unsafe.string());
  Process refused(args, (dir / "refused.out").string());
  EXPECT_EQ(refused.Wait(std::chrono::seconds(20)), 2);
  EXPECT_NE(ReadFile(dir / "refused.out").find("'seed' differs"), std::string::npos) << ReadFile(dir / "refused.out");

  const auto safe = dir / "safe.textproto";
  std::ofstream(safe) << "preset: \"smoke\"\ncluster { task_timeout_seconds: 45 }\ncheckpoint { keep: 5 }\n";
  args.back() = safe.string();
  Process resumed(args, (dir / "master.out").string());
  ASSERT_EQ(resumed.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir / "master.out");
  EXPECT_NE(ReadFile(dir / "log" / "master.log").find("resume with a changed config: cluster.task_timeout_seconds"),
            std::string::npos);
  ExpectSameResults(dir);
  // Resuming a finished run only rewrites the same tables.
  Process finished(Resume(dir, 1), (dir / "finished.out").string());
  EXPECT_EQ(finished.Wait(std::chrono::seconds(60)), 0) << ReadFile(dir / "finished.out");
  ExpectSameResults(dir);
}

// signature.unchanged_mutants REDRAW: a run killed while a signature job is half done (some of its
// mutants' results are in the checkpoint, the rest are not) resumes to the bytes of a run never
// interrupted, and the redrawn mutants are really there (no clone, some mutants drawn twice or more).
constexpr const char* kRedrawConfig =
    "preset: \"smoke\"\nsignature { mutants: 10 unchanged_mutants: UNCHANGED_MUTANTS_REDRAW }\n";

// Whether the newest checkpoint holds a signature job with some but not all of its results.
bool SignatureHalfDone(const std::filesystem::path& dir) {
  try {
    const v1::Checkpoint checkpoint = checkpoint::LoadNewestCheckpoint(dir / "checkpoint");  // alive for the loop
    for (const auto& job : checkpoint.jobs())
      if (job.has_signature() && !job.signature().done() && job.partial_size() > 0) return true;
  } catch (const std::exception&) {
  }
  return false;
}

TEST(RedrawResumeTest, KilledInTheMiddleOfASignatureResumesToIdenticalResults) {
  const Tree reference = RunSmoke("redraw_reference", 2, kRedrawConfig);
  // The reference redrew: no mutant is its champion, and some took more than one call.
  const std::string signature = ReadFile(RunDirFor("redraw_reference") / "results" / "signature.csv");
  std::size_t rows = 0, redrawn = 0;
  std::istringstream lines(signature);
  std::string line;
  std::getline(lines, line);
  ASSERT_TRUE(line.ends_with(",genome_unchanged,draws,predicted_unchanged")) << line;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    ASSERT_EQ(fields.size(), 14u) << line;
    EXPECT_EQ(fields[11], "0") << line;  // genome_unchanged
    redrawn += fields[12] != "1";
    ++rows;
  }
  EXPECT_EQ(rows, 5u * 3 * 10);
  EXPECT_GT(redrawn, 0u);

  const auto dir = FreshRunDir("redraw_killed");
  std::filesystem::create_directories(dir);
  const auto config = dir.parent_path() / (dir.filename().string() + ".textproto");
  std::ofstream(config) << kRedrawConfig;
  std::vector<std::string> run = MasterRun(dir, 2);
  run[2] = "--config";
  run[3] = config.string();
  {
    Process master(run, (dir / "master.out").string());
    int code = -1;
    while ((code = master.Wait(std::chrono::milliseconds(20))) == -1 && !SignatureHalfDone(dir)) {
    }
    ASSERT_EQ(code, -1) << "the run finished before a checkpoint caught a signature half done";
    master.Signal(SIGKILL);
    master.Wait(std::chrono::seconds(10));
  }
  Process resumed(Resume(dir, 2), (dir / "master.out").string());
  ASSERT_EQ(resumed.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir / "master.out");
  const Tree actual = TreeContents(dir / "results");
  ASSERT_EQ(actual.size(), reference.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_EQ(actual[i].first, reference[i].first);
    EXPECT_TRUE(actual[i].second == reference[i].second) << "differs: " << actual[i].first;
  }
}

}  // namespace
}  // namespace evosig
