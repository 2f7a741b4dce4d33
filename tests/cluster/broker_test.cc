// The Broker driven by fake workers: DEALER sockets in the test, over inproc:// on the broker's own
// context, so every exchange is in-process and the test thread serves both sides. Nothing waits a
// fixed time: each step serves the broker until the awaited event happens, within a generous bound.
#include "master/cluster/broker.h"

#include <gtest/gtest.h>

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>

#include "common/sim/settings.h"
#include "common/transport/protocol.h"
#include "common/util/contact_bits.h"

namespace evosig::cluster {
namespace {

using namespace std::chrono_literals;
constexpr auto kBound = 10s;  // only reached when the awaited event never comes

v1::EvaluationTask MakeTask(std::uint64_t id) {
  v1::EvaluationTask task;
  task.set_task_id(id);
  *task.mutable_settings() = sim::DefaultSimulationSettings();
  return task;
}

// A result of the shape the broker checks for (the task's contact matrix), tagged by `x`.
v1::EvaluationResult ResultFor(const v1::EvaluationTask& task, double x) {
  v1::EvaluationResult r;
  const auto rows = static_cast<std::uint32_t>(sim::ControlSteps(task.settings()));
  r.set_task_id(task.task_id());
  r.set_x(x);
  r.set_contact_rows(rows);
  r.set_contact_legs(6);
  r.set_contacts(std::string(util::PackedBytes(rows * 6ULL), '\0'));
  return r;
}

class FakeWorker {
 public:
  FakeWorker(zmq::context_t& context, const std::string& endpoint, const std::string& identity)
      : socket_(context, zmq::socket_type::dealer) {
    socket_.set(zmq::sockopt::routing_id, identity);
    socket_.set(zmq::sockopt::linger, 0);
    socket_.connect(endpoint);
  }

  void Send(const v1::Envelope& envelope) { socket_.send(transport::Pack(envelope), zmq::send_flags::none); }
  void SendFrames(const std::vector<std::string>& frames) {
    for (std::size_t i = 0; i < frames.size(); ++i)
      socket_.send(zmq::buffer(frames[i]), i + 1 < frames.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
  }
  void Hello(std::uint32_t capacity, const std::string& build = transport::BuildId(),
             std::uint32_t version = transport::kProtocolVersion) {
    auto e = transport::MakeEnvelope();
    e.set_protocol_version(version);
    e.mutable_hello()->set_build_id(build);
    e.mutable_hello()->set_capacity(capacity);
    e.mutable_hello()->set_host("test");
    Send(e);
  }
  void Heartbeat() {
    auto e = transport::MakeEnvelope();
    e.mutable_heartbeat();
    Send(e);
  }
  void Answer(const v1::EvaluationTask& task, double x) {
    auto e = transport::MakeEnvelope();
    *e.mutable_outcome()->mutable_result() = ResultFor(task, x);
    Send(e);
  }
  void Fail(std::uint64_t task_id, const std::string& message) {
    auto e = transport::MakeEnvelope();
    e.mutable_outcome()->mutable_failure()->set_task_id(task_id);
    e.mutable_outcome()->mutable_failure()->set_message(message);
    Send(e);
  }
  // The next waiting message other than the broker's heartbeats.
  std::optional<v1::Envelope> TryReceive() {
    zmq::message_t frame;
    while (socket_.recv(frame, zmq::recv_flags::dontwait)) {
      std::string error;
      auto e = transport::Unpack(frame, error);
      EXPECT_TRUE(e) << error;
      if (e && !e->has_heartbeat()) return e;
    }
    return std::nullopt;
  }

 private:
  zmq::socket_t socket_;
};

class BrokerTest : public ::testing::Test {
 protected:
  // Heartbeats and liveness far beyond a test's length unless a test is about them.
  static BrokerSettings Quiet() {
    BrokerSettings s;
    s.heartbeat_interval_ms = 60000;
    s.liveness = 1000;
    return s;
  }
  void Start(BrokerSettings settings = Quiet()) {
    static int n = 0;
    settings.bind = "inproc://broker-test-" + std::to_string(n++);
    broker_ = std::make_unique<Broker>(context_, settings);
  }
  FakeWorker& Connect(const std::string& identity) {
    return workers_.emplace_back(context_, broker_->endpoint(), identity);
  }

  // Serves the broker until `done` holds; false if it never did within kBound.
  bool ServeUntil(const std::function<bool()>& done) {
    const auto until = std::chrono::steady_clock::now() + kBound;
    while (!done()) {
      if (std::chrono::steady_clock::now() > until) return false;
      for (auto& c : broker_->Poll(1ms)) completed_.push_back(std::move(c));
    }
    return true;
  }
  v1::Envelope Next(FakeWorker& worker) {
    std::optional<v1::Envelope> got;
    if (!ServeUntil([&] { return (got = worker.TryReceive()).has_value(); })) {
      ADD_FAILURE() << "the worker got no message";
      return {};
    }
    return *got;
  }
  v1::EvaluationTask NextTask(FakeWorker& worker) {
    const auto e = Next(worker);
    EXPECT_TRUE(e.has_task()) << e.ShortDebugString();
    return e.task();
  }
  FakeWorker& Join(const std::string& identity, std::uint32_t capacity) {
    FakeWorker& w = Connect(identity);
    w.Hello(capacity);
    EXPECT_TRUE(Next(w).has_welcome());
    return w;
  }
  // A few complete turns of the broker, in which it would have dispatched whatever it could.
  void Turns() {
    for (int i = 0; i < 5; ++i)
      for (auto& c : broker_->Poll(0ms)) completed_.push_back(std::move(c));
  }

  zmq::context_t context_;  // declared first: destroyed after every socket
  std::unique_ptr<Broker> broker_;
  std::deque<FakeWorker> workers_;
  std::vector<CompletedTask> completed_;
};

TEST_F(BrokerTest, AMatchingHelloIsWelcomedWithTheHeartbeatSettings) {
  auto settings = Quiet();
  settings.liveness = 7;
  Start(settings);
  FakeWorker& w = Connect("w1");
  w.Hello(4);
  const auto reply = Next(w);
  ASSERT_TRUE(reply.has_welcome());
  EXPECT_EQ(reply.welcome().heartbeat_interval_ms(), 60000u);
  EXPECT_EQ(reply.welcome().liveness(), 7u);
  EXPECT_EQ(broker_->worker_count(), 1u);
}

TEST_F(BrokerTest, AHelloOfAnotherProtocolVersionIsRefusedWithTheReason) {
  Start();
  FakeWorker& w = Connect("old");
  w.Hello(1, transport::BuildId(), transport::kProtocolVersion + 1);
  const auto reply = Next(w);
  ASSERT_TRUE(reply.has_refuse());
  EXPECT_NE(reply.refuse().reason().find("protocol version " + std::to_string(transport::kProtocolVersion + 1)),
            std::string::npos)
      << reply.refuse().reason();
  EXPECT_EQ(broker_->worker_count(), 0u);
  EXPECT_EQ(broker_->stats().refused, 1u);
}

TEST_F(BrokerTest, AHelloOfAnotherBuildIsRefusedNamingBothBuilds) {
  auto settings = Quiet();
  settings.expected_build_id = "master-build";
  Start(settings);
  FakeWorker& other = Connect("other");
  other.Hello(1, "worker-build");
  const auto reply = Next(other);
  ASSERT_TRUE(reply.has_refuse());
  EXPECT_NE(reply.refuse().reason().find("worker-build"), std::string::npos) << reply.refuse().reason();
  EXPECT_NE(reply.refuse().reason().find("master-build"), std::string::npos) << reply.refuse().reason();
  EXPECT_EQ(broker_->worker_count(), 0u);
  FakeWorker& same = Connect("same");
  same.Hello(1, "master-build");
  EXPECT_TRUE(Next(same).has_welcome());
  EXPECT_EQ(broker_->worker_count(), 1u);
}

TEST_F(BrokerTest, AHelloWithOtherDefaultSettingsIsRefused) {
  auto settings = Quiet();
  settings.expected_settings_hash = 1234;
  Start(settings);
  FakeWorker& w = Connect("w");
  w.Hello(1);  // hash 0: not the master's
  const auto reply = Next(w);
  ASSERT_TRUE(reply.has_refuse());
  EXPECT_NE(reply.refuse().reason().find("settings"), std::string::npos) << reply.refuse().reason();
}

// The surrogate (rehearsals) and physics never mix: each refusal names which side is which.
TEST_F(BrokerTest, ASurrogateWorkerIsRefusedByAPhysicsRunAndThePhysicsOneByASurrogateRun) {
  for (const bool surrogate_run : {false, true}) {
    auto settings = Quiet();
    settings.expected_settings_hash = 1234;
    settings.surrogate = surrogate_run;
    Start(settings);
    FakeWorker& w = Connect(surrogate_run ? "physics-worker" : "surrogate-worker");
    auto e = transport::MakeEnvelope();
    e.mutable_hello()->set_build_id(transport::BuildId());
    e.mutable_hello()->set_capacity(1);
    e.mutable_hello()->set_default_settings_hash(1234);  // even with the master's hash
    e.mutable_hello()->set_surrogate(!surrogate_run);
    w.Send(e);
    const auto reply = Next(w);
    ASSERT_TRUE(reply.has_refuse());
    EXPECT_NE(reply.refuse().reason().find(surrogate_run ? "only workers started with --surrogate"
                                                         : "surrogate worker (--surrogate) cannot join a physics run"),
              std::string::npos)
        << reply.refuse().reason();
    EXPECT_EQ(broker_->worker_count(), 0u);
  }
}

TEST_F(BrokerTest, TasksAreHandedOutUpToTheWorkersCredit) {
  Start();
  FakeWorker& w = Join("w", 2);
  for (std::uint64_t id = 1; id <= 5; ++id) broker_->Submit(MakeTask(id));
  const auto first = NextTask(w);
  const auto second = NextTask(w);
  EXPECT_EQ(first.task_id(), 1u);
  EXPECT_EQ(second.task_id(), 2u);
  Turns();
  EXPECT_FALSE(w.TryReceive()) << "a third task beyond a credit of 2";
  // Each answer frees one credit, and one more task comes.
  w.Answer(first, 1.0);
  EXPECT_EQ(NextTask(w).task_id(), 3u);
  Turns();
  EXPECT_FALSE(w.TryReceive());
  EXPECT_EQ(broker_->outstanding(), 4u);
}

TEST_F(BrokerTest, AResultIsAcceptedOnceAndItsDuplicateIgnored) {
  Start();
  FakeWorker& w = Join("w", 1);
  broker_->Submit(MakeTask(7));
  const auto task = NextTask(w);
  w.Answer(task, 2.5);
  ASSERT_TRUE(ServeUntil([&] { return !completed_.empty(); }));
  ASSERT_EQ(completed_.size(), 1u);
  EXPECT_EQ(completed_[0].task_id, 7u);
  EXPECT_TRUE(completed_[0].ok);
  EXPECT_EQ(completed_[0].result.x(), 2.5);
  w.Answer(task, 9.0);
  ASSERT_TRUE(ServeUntil([&] { return broker_->stats().duplicates == 1; }));
  EXPECT_EQ(completed_.size(), 1u);
  EXPECT_EQ(broker_->outstanding(), 0u);
}

TEST_F(BrokerTest, AResultFromAWorkerTheTaskWasNotSentToIsIgnored) {
  Start();
  FakeWorker& holder = Join("holder", 1);
  broker_->Submit(MakeTask(3));
  const auto task = NextTask(holder);
  FakeWorker& intruder = Join("intruder", 1);
  intruder.Answer(task, -1.0);
  ASSERT_TRUE(ServeUntil([&] { return broker_->stats().duplicates == 1; }));
  EXPECT_TRUE(completed_.empty());
  EXPECT_EQ(broker_->outstanding(), 1u);
  holder.Answer(task, 4.0);
  ASSERT_TRUE(ServeUntil([&] { return !completed_.empty(); }));
  EXPECT_EQ(completed_[0].result.x(), 4.0);
}

TEST_F(BrokerTest, AnUnknownPeerIsToldToSayHelloAgainAndItsResultIgnored) {
  Start();
  broker_->Submit(MakeTask(5));
  FakeWorker& stranger = Connect("stranger");
  stranger.Answer(MakeTask(5), 1.0);
  EXPECT_TRUE(Next(stranger).has_reconnect());
  EXPECT_EQ(broker_->stats().duplicates, 1u);
  EXPECT_TRUE(completed_.empty());
  EXPECT_EQ(broker_->outstanding(), 1u);
}

TEST_F(BrokerTest, ASilentWorkerIsForgottenAndItsTaskSentToAnother) {
  auto settings = Quiet();
  settings.heartbeat_interval_ms = 50;
  settings.liveness = 4;  // forgotten after 200 ms of silence
  Start(settings);
  FakeWorker& silent = Join("silent", 1);
  broker_->Submit(MakeTask(11));
  EXPECT_EQ(NextTask(silent).task_id(), 11u);
  ASSERT_TRUE(ServeUntil([&] { return broker_->worker_count() == 0; }));
  EXPECT_EQ(broker_->stats().workers_lost, 1u);
  EXPECT_EQ(broker_->stats().resent, 1u);
  EXPECT_EQ(broker_->outstanding(), 1u);
  FakeWorker& other = Join("other", 1);
  const auto again = NextTask(other);
  EXPECT_EQ(again.task_id(), 11u);
  other.Answer(again, 6.0);
  ASSERT_TRUE(ServeUntil([&] { return !completed_.empty(); }));
  EXPECT_TRUE(completed_[0].ok);
  EXPECT_EQ(completed_[0].result.x(), 6.0);
  // The forgotten worker, heard from again, is asked to register anew.
  silent.Heartbeat();
  EXPECT_TRUE(Next(silent).has_reconnect());
}

TEST_F(BrokerTest, ATaskFailingMaxAttemptsTimesCompletesAsFailed) {
  auto settings = Quiet();
  settings.max_attempts = 3;
  Start(settings);
  FakeWorker& w = Join("w", 1);
  broker_->Submit(MakeTask(21));
  for (int attempt = 1; attempt <= 3; ++attempt) {
    const auto task = NextTask(w);
    ASSERT_EQ(task.task_id(), 21u) << "attempt " << attempt;
    EXPECT_TRUE(completed_.empty()) << "completed before attempt " << attempt;
    w.Fail(21, "invalid genome: attempt " + std::to_string(attempt));
  }
  ASSERT_TRUE(ServeUntil([&] { return !completed_.empty(); }));
  EXPECT_FALSE(completed_[0].ok);
  EXPECT_EQ(completed_[0].task_id, 21u);
  EXPECT_NE(completed_[0].failure.find("failed on 3 attempts"), std::string::npos) << completed_[0].failure;
  EXPECT_NE(completed_[0].failure.find("invalid genome: attempt 3"), std::string::npos) << completed_[0].failure;
  EXPECT_EQ(broker_->stats().resent, 2u);
  EXPECT_EQ(broker_->outstanding(), 0u);
}

TEST_F(BrokerTest, AResultOfTheWrongShapeCountsAsAFailure) {
  auto settings = Quiet();
  settings.max_attempts = 1;
  Start(settings);
  FakeWorker& w = Join("w", 1);
  broker_->Submit(MakeTask(8));
  auto task = NextTask(w);
  task.mutable_settings()->set_duration(task.settings().duration() / 2);  // half the rows the broker expects
  w.Answer(task, 1.0);
  ASSERT_TRUE(ServeUntil([&] { return !completed_.empty(); }));
  EXPECT_FALSE(completed_[0].ok);
  EXPECT_NE(completed_[0].failure.find("contact matrix"), std::string::npos) << completed_[0].failure;
}

TEST_F(BrokerTest, MalformedFramesAreCountedAndDroppedWithoutHarm) {
  Start();
  FakeWorker& w = Join("w", 1);
  broker_->Submit(MakeTask(31));
  const auto task = NextTask(w);
  FakeWorker& hostile = Connect("hostile");
  hostile.SendFrames({std::string("\x0a\xff\x01", 3)});  // a truncated field: not an Envelope
  hostile.SendFrames({""});                              // an Envelope without a body
  hostile.SendFrames({"two", "frames"});
  auto wrong_version = transport::MakeEnvelope();
  wrong_version.set_protocol_version(transport::kProtocolVersion + 9);
  wrong_version.mutable_heartbeat();
  hostile.Send(wrong_version);
  auto unexpected = transport::MakeEnvelope();  // a master's message, from a peer
  unexpected.mutable_welcome();
  hostile.Send(unexpected);
  ASSERT_TRUE(ServeUntil([&] { return broker_->stats().malformed == 5; }));
  // The real worker's task is unaffected.
  w.Answer(task, 3.0);
  ASSERT_TRUE(ServeUntil([&] { return !completed_.empty(); }));
  EXPECT_TRUE(completed_[0].ok);
  EXPECT_EQ(completed_[0].result.x(), 3.0);
  EXPECT_EQ(broker_->worker_count(), 1u);
  EXPECT_EQ(broker_->stats().malformed, 5u);
}

}  // namespace
}  // namespace evosig::cluster

namespace evosig::cluster {
namespace {

TEST_F(BrokerTest, CreditIsSpreadOverWorkersAndRefilledWhenAResultFreesIt) {
  Start();
  FakeWorker& wide = Join("wide", 2);
  FakeWorker& narrow = Join("narrow", 1);
  for (std::uint64_t id = 1; id <= 4; ++id) broker_->Submit(MakeTask(id));
  NextTask(wide);
  NextTask(wide);
  const auto held = NextTask(narrow);
  Turns();
  EXPECT_FALSE(wide.TryReceive().has_value()) << "a worker got more tasks than its capacity";
  EXPECT_FALSE(narrow.TryReceive().has_value()) << "a worker got more tasks than its capacity";
  narrow.Answer(held, 1.0);
  const auto next = NextTask(narrow);  // its freed credit takes the waiting task
  EXPECT_NE(next.task_id(), held.task_id());
  EXPECT_EQ(broker_->outstanding(), 3u);
}

}  // namespace
}  // namespace evosig::cluster

namespace evosig::cluster {
namespace {

// An outage loses every task in flight; that must never turn a task into a recorded failure.
TEST_F(BrokerTest, TasksLostWithTheirWorkersAreSentAgainNotFailed) {
  auto settings = Quiet();
  settings.heartbeat_interval_ms = 50;
  settings.liveness = 4;
  settings.max_attempts = 1;  // a single counted failure would end the task
  Start(settings);
  for (const char* name : {"lost-1", "lost-2"}) {
    FakeWorker& doomed = Join(name, 1);
    if (broker_->outstanding() == 0) broker_->Submit(MakeTask(31));
    EXPECT_EQ(NextTask(doomed).task_id(), 31u);
    ASSERT_TRUE(ServeUntil([&] { return broker_->worker_count() == 0; }));
  }
  EXPECT_TRUE(completed_.empty()) << "a lost task was recorded as failed";
  FakeWorker& steady = Join("steady", 1);
  const auto task = NextTask(steady);
  steady.Answer(task, 2.0);
  ASSERT_TRUE(ServeUntil([&] { return !completed_.empty(); }));
  EXPECT_TRUE(completed_[0].ok);
  EXPECT_EQ(broker_->stats().resent, 2u);
}

TEST_F(BrokerTest, ATaskLostWithMaxLossesWorkersCompletesAsFailed) {
  auto settings = Quiet();
  settings.heartbeat_interval_ms = 50;
  settings.liveness = 4;
  settings.max_losses = 2;
  Start(settings);
  broker_->Submit(MakeTask(41));
  for (const char* name : {"crashed-1", "crashed-2"}) {
    FakeWorker& doomed = Join(name, 1);
    EXPECT_EQ(NextTask(doomed).task_id(), 41u);
    ASSERT_TRUE(ServeUntil([&] { return broker_->worker_count() == 0; }));
  }
  ASSERT_EQ(completed_.size(), 1u);
  EXPECT_FALSE(completed_[0].ok);
  EXPECT_NE(completed_[0].failure.find("lost with 2 workers"), std::string::npos) << completed_[0].failure;
}

}  // namespace
}  // namespace evosig::cluster
