// The evolution and analysis stages over real processes on loopback: a master, workers, faults.
#include <gtest/gtest.h>

#include <random>
#include <zmq.hpp>

#include "common/transport/protocol.h"
#include "proto/wire.pb.h"
#include "tests/support/smoke_run.h"

namespace evosig {
namespace {

using namespace evosig::testing;
using Tree = std::vector<std::pair<std::string, std::string>>;

class Cluster : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { reference_ = new Tree(RunSmoke("reference_2workers", 2)); }
  static void TearDownTestSuite() { delete reference_; }
  static const Tree& Reference() { return *reference_; }

  static void ExpectSameResults(const Tree& actual) {
    ASSERT_EQ(actual.size(), Reference().size());
    for (std::size_t i = 0; i < actual.size(); ++i) {
      EXPECT_EQ(actual[i].first, Reference()[i].first);
      EXPECT_TRUE(actual[i].second == Reference()[i].second) << "differs: " << actual[i].first;
    }
  }

 private:
  static Tree* reference_;
};
Tree* Cluster::reference_ = nullptr;

TEST_F(Cluster, ReferenceRunWroteEveryTable) {
  std::set<std::string> names;
  for (const auto& [name, bytes] : Reference()) names.insert(name);
  for (const char* table : {"evolution.csv", "champions.csv", "signature.csv", "recovery.csv", "recovery_summary.csv"})
    EXPECT_TRUE(names.count(table)) << table;
  // 5 encodings x (3 generations + the initial population) rows, plus the header.
  for (const auto& [name, bytes] : Reference()) {
    if (name != "evolution.csv") continue;
    EXPECT_EQ(std::count(bytes.begin(), bytes.end(), '\n'), 1 + 5 * 4);
  }
}

TEST_F(Cluster, OneWorkerGivesByteIdenticalResults) { ExpectSameResults(RunSmoke("one_worker", 1)); }

// The number the master's last line gives as "(N reused, ...".
std::uint64_t ReusedEvaluations(const std::string& log) {
  const auto at = log.find(" reused, ");
  if (at == std::string::npos) return 0;
  const auto start = log.rfind('(', at);
  return std::stoull(log.substr(start + 1, at - start - 1));
}

TEST_F(Cluster, ReusingKnownResultsChangesNoByteOfTheResults) {
  const std::uint64_t reused = ReusedEvaluations(ReadFile(RunDirFor("reference_2workers") / "log" / "master.log"));
  EXPECT_GT(reused, 0u) << "the reference run (reuse on by default) reused nothing";
  const auto dir = RunDirFor("no_reuse");
  ExpectSameResults(RunSmoke("no_reuse", 2, "preset: \"smoke\"\ncluster { reuse_evaluations: false }\n"));
  EXPECT_EQ(ReusedEvaluations(ReadFile(dir / "log" / "master.log")), 0u);
}

TEST_F(Cluster, KilledAndFrozenWorkersDoNotChangeTheResults) {
  const auto dir = FreshRunDir("faults");
  std::filesystem::create_directories(dir);
  Process master(MasterRun(dir, 0), (dir / "master.out").string());
  ASSERT_TRUE(WaitForFile(dir / "master.endpoint", std::chrono::seconds(20)));
  Process doomed(WorkerFor(dir), (dir / "doomed.out").string());
  Process frozen(WorkerFor(dir), (dir / "frozen.out").string());
  Process steady(WorkerFor(dir), (dir / "steady.out").string());
  // Once all three have joined (and so hold tasks), kill one mid-task and freeze another; thaw it
  // only after the master has given up on both. Events, not times: a slow machine only waits longer.
  const auto log_file = dir / "log" / "master.log";
  ASSERT_TRUE(WaitUntil([&] { return CountInFile(log_file, " joined ") >= 3; }, std::chrono::seconds(120)));
  doomed.Signal(SIGKILL);
  frozen.Signal(SIGSTOP);
  EXPECT_TRUE(WaitUntil([&] { return CountInFile(log_file, "lost worker") >= 2; }, std::chrono::seconds(120)));
  frozen.Signal(SIGCONT);  // it comes back with stale results, which must be dropped or be identical
  ASSERT_EQ(master.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir / "master.out");
  const std::string log = ReadFile(dir / "log" / "master.log");
  EXPECT_NE(log.find("lost worker"), std::string::npos) << "the faults were not noticed";
  ExpectSameResults(TreeContents(dir / "results"));
}

// A peer that speaks garbage at the master's ROUTER while the experiment runs.
class RogueClient {
 public:
  explicit RogueClient(const std::string& endpoint) : socket_(context_, zmq::socket_type::dealer) {
    socket_.set(zmq::sockopt::linger, 0);
    socket_.connect(endpoint);
  }
  void SendRaw(const std::string& bytes) { socket_.send(zmq::buffer(bytes), zmq::send_flags::none); }
  void Send(const v1::Envelope& e) { SendRaw(e.SerializeAsString()); }
  std::optional<v1::Envelope> Receive(std::chrono::milliseconds timeout) {
    zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      zmq::poll(&item, 1, std::chrono::milliseconds(50));
      if (!(item.revents & ZMQ_POLLIN)) continue;
      zmq::message_t frame;
      (void)socket_.recv(frame);
      v1::Envelope e;
      if (e.ParseFromArray(frame.data(), static_cast<int>(frame.size())) && !e.has_heartbeat()) return e;
    }
    return std::nullopt;
  }

 private:
  zmq::context_t context_;
  zmq::socket_t socket_;
};

TEST_F(Cluster, MalformedMessagesAreDroppedAndChangeNothing) {
  const auto dir = FreshRunDir("malformed");
  std::filesystem::create_directories(dir);
  Process master(MasterRun(dir, 2), (dir / "master.out").string());
  ASSERT_TRUE(WaitForFile(dir / "master.endpoint", std::chrono::seconds(20)));
  const std::string endpoint = EndpointOf(dir);
  RogueClient rogue(endpoint);
  std::mt19937_64 noise(7);
  for (int i = 0; i < 50; ++i) {
    std::string bytes(1 + noise() % 300, '\0');
    for (auto& b : bytes) b = static_cast<char>(noise());
    rogue.SendRaw(bytes);  // random bytes
  }
  auto result = transport::MakeEnvelope();
  result.mutable_outcome()->mutable_result()->set_task_id(12345);  // an unknown task
  result.mutable_outcome()->mutable_result()->set_y(99);
  rogue.Send(result);
  const std::string whole = result.SerializeAsString();
  rogue.SendRaw(whole.substr(0, whole.size() / 2));  // truncated protobuf
  auto wrong = result;
  wrong.set_protocol_version(transport::kProtocolVersion + 7);
  rogue.Send(wrong);                             // a result from another protocol version
  rogue.Send(transport::MakeEnvelope());         // no body
  for (std::uint64_t id = 0; id < 2000; ++id) {  // guessing live task ids: never accepted from a stranger
    auto guess = result;
    guess.mutable_outcome()->mutable_result()->set_task_id(id);
    rogue.Send(guess);
  }
  ASSERT_EQ(master.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir / "master.out");
  const std::string log = ReadFile(dir / "log" / "master.log");
  EXPECT_NE(log.find("dropped a malformed message"), std::string::npos);
  ExpectSameResults(TreeContents(dir / "results"));
}

TEST_F(Cluster, WorkerOfAnotherProtocolVersionIsRefusedWithTheReason) {
  const auto dir = FreshRunDir("version");
  std::filesystem::create_directories(dir);
  Process master(MasterRun(dir, 0), (dir / "master.out").string());
  ASSERT_TRUE(WaitForFile(dir / "master.endpoint", std::chrono::seconds(20)));
  const std::string endpoint = EndpointOf(dir);
  RogueClient old_worker(endpoint);
  auto hello = transport::MakeEnvelope();
  hello.set_protocol_version(transport::kProtocolVersion + 1);
  hello.mutable_hello()->set_build_id(transport::BuildId());
  hello.mutable_hello()->set_capacity(2);
  old_worker.Send(hello);
  const auto reply = old_worker.Receive(std::chrono::seconds(10));
  ASSERT_TRUE(reply.has_value());
  ASSERT_TRUE(reply->has_refuse());
  EXPECT_NE(reply->refuse().reason().find("protocol version " + std::to_string(transport::kProtocolVersion + 1)),
            std::string::npos)
      << reply->refuse().reason();
  // A build mismatch is refused too, and says so.
  RogueClient other_build(endpoint);
  hello.set_protocol_version(transport::kProtocolVersion);
  hello.mutable_hello()->set_build_id("not-this-build");
  other_build.Send(hello);
  const auto second = other_build.Receive(std::chrono::seconds(10));
  ASSERT_TRUE(second.has_value() && second->has_refuse());
  EXPECT_NE(second->refuse().reason().find("not-this-build"), std::string::npos);
  master.Signal(SIGTERM);
  EXPECT_EQ(master.Wait(std::chrono::seconds(20)), 0);
}

TEST_F(Cluster, RunRefusesADirectoryThatHoldsARun) {
  const auto dir = FreshRunDir("twice");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "config.textproto") << "preset: \"smoke\"\n";
  Process master(MasterRun(dir, 0), (dir / "master.out").string());
  EXPECT_EQ(master.Wait(std::chrono::seconds(20)), 2);
  EXPECT_NE(ReadFile(dir / "master.out").find("resume"), std::string::npos);
}

}  // namespace
}  // namespace evosig

namespace evosig {
namespace {

TEST_F(Cluster, NonLoopbackBindNeedsCurveOrAnExplicitInsecure) {
  const auto dir = FreshRunDir("insecure");
  std::filesystem::create_directories(dir);
  auto args = MasterRun(dir, 0);
  args.insert(args.end(), {"--bind", "tcp://*:0"});
  Process master(args, (dir / "master.out").string());
  EXPECT_EQ(master.Wait(std::chrono::seconds(20)), 2);
  EXPECT_NE(ReadFile(dir / "master.out").find("without authentication: pass --curve"), std::string::npos)
      << ReadFile(dir / "master.out");
  EXPECT_FALSE(std::filesystem::exists(dir / "config.textproto"));  // nothing started
}

TEST_F(Cluster, WithCurveOnlyAuthorizedWorkersGetTasksOrSubmitResults) {
  const auto dir = FreshRunDir("curve");
  std::filesystem::create_directories(dir);
  const auto stranger = dir.parent_path() / (dir.filename().string() + "_stranger");
  Process keygen({kWorker, "keygen", "--out", stranger.string()}, (dir / "keygen.out").string());
  ASSERT_EQ(keygen.Wait(std::chrono::seconds(10)), 0);
  auto args = MasterRun(dir, 1);  // its local worker is authorized automatically
  args.push_back("--curve");
  Process master(args, (dir / "master.out").string());
  ASSERT_TRUE(WaitForFile(dir / "master.endpoint", std::chrono::seconds(20)));
  const std::string endpoint = EndpointOf(dir);
  // A worker with a key the master never authorized, and one with no keys at all.
  Process unauthorized({kWorker, "--connect", endpoint, "--master-key", (dir / "keys" / "master.pub").string(), "--key",
                        stranger.string() + ".key", "--max-silence", "20"},
                       (dir / "unauthorized.out").string());
  Process plaintext({kWorker, "--connect", endpoint, "--max-silence", "20"}, (dir / "plaintext.out").string());
  // A plaintext peer guessing task ids.
  RogueClient rogue(endpoint);
  auto result = transport::MakeEnvelope();
  for (std::uint64_t id = 0; id < 500; ++id) {
    result.mutable_outcome()->mutable_result()->set_task_id(id);
    rogue.Send(result);
  }
  ASSERT_EQ(master.Wait(std::chrono::seconds(240)), 0) << ReadFile(dir / "master.out");
  const std::string log = ReadFile(dir / "log" / "master.log");
  std::size_t joined = 0;
  for (auto at = log.find("joined"); at != std::string::npos; at = log.find("joined", at + 1)) ++joined;
  EXPECT_EQ(joined, 1u) << log;  // only the authorized local worker
  EXPECT_NE(log.find("is not in"), std::string::npos) << "the unauthorized key was not refused";
  EXPECT_EQ(log.find("dropped"), std::string::npos) << "plaintext frames reached the broker";
  ExpectSameResults(TreeContents(dir / "results"));
}

}  // namespace
}  // namespace evosig

namespace evosig {
namespace {

TEST_F(Cluster, ReportOfTheSmokeExperimentHoldsEveryFigureAndTable) {
  const auto dir = RunDirFor("reference_2workers");
  Process report({kMaster, "report", dir.string()}, (dir / "report.out").string());
  ASSERT_EQ(report.Wait(std::chrono::seconds(300)), 0) << ReadFile(dir / "report.out");
  const std::string html = ReadFile(dir / "report" / "index.html");
  for (const char* id : {"fig-performance-timeline", "fig-final-performance", "fig-signature-density", "fig-beneficial",
                         "fig-beneficial-strict", "fig-signature-intensities", "fig-recovery-timeline",
                         "fig-recovery-proportion", "fig-recovery-generations", "fig-champion-gaits"}) {
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
    EXPECT_TRUE(std::filesystem::exists(dir / "report" / "figures" / (std::string(id) + ".svg"))) << id;
  }
  for (const char* table : {"Table S1", "Table S2", "Table S3", "Table S4", "Table S5", "Kruskal"})
    EXPECT_NE(html.find(table), std::string::npos) << table;
  for (const char* stats :
       {"s1_final_performance.csv", "s2_beneficial_mutations.csv", "s3_recovery_scenario1.csv",
        "s4_recovery_scenario2.csv", "s5_recovery_scenario3.csv", "kruskal_wallis.csv", "medians.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "results" / "stats" / stats)) << stats;
  EXPECT_TRUE(std::filesystem::exists(dir / "results" / "beneficial.csv"));
}

}  // namespace
}  // namespace evosig
