#include "worker/worker_loop.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <deque>
#include <random>
#include <thread>

#include "common/eval/surrogate.h"
#include "common/transport/curve_keys.h"
#include "common/transport/endpoint_file.h"
#include "common/transport/protocol.h"
#include "common/util/host_name.h"
#include "worker/evaluator_thread.h"

namespace evosig::worker {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::atomic<bool> g_signalled{false};
void OnSignal(int) { g_signalled = true; }

// Paranoid-Pirate style reconnection: a fresh socket (and routing id) per attempt, with backoff.
class MasterConnection {
 public:
  MasterConnection(zmq::context_t& context, const WorkerOptions& options)
      : context_(context), options_(options), endpoint_(options.endpoint) {
    if (!options.master_key_file.empty()) {
      master_key_ = transport::ReadKeyFile(options.master_key_file);
      secret_key_ = transport::ReadKeyFile(options.key_file);
      public_key_ = transport::PublicKeyOf(secret_key_);
    }
  }

  // The endpoint to use now: the rendezvous file's if it names one.
  std::string Wanted() const {
    if (options_.endpoint_file.empty()) return endpoint_;
    const std::string named = transport::ReadEndpointFile(options_.endpoint_file);
    return named.empty() ? endpoint_ : named;
  }
  bool Moved() const { return Wanted() != endpoint_; }
  const std::string& endpoint() const { return endpoint_; }

  void Open() {
    if (const std::string wanted = Wanted(); wanted != endpoint_) {
      spdlog::info("the master's endpoint is now {} (was {})", wanted, endpoint_.empty() ? "unknown" : endpoint_);
      endpoint_ = wanted;
    }
    socket_ = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::dealer);
    socket_->set(zmq::sockopt::linger, 0);
    socket_->set(zmq::sockopt::maxmsgsize, transport::kMaxMessageBytes);
    // ZeroMQ retries a refused or unresolvable endpoint by itself every 1-2 s (its own jitter) for as
    // long as this socket lives. No exponential backoff inside the socket (reconnect_ivl_max unset):
    // the backoff below only spaces fresh sockets, and a doubling one in here kept a worker away
    // from a restarted master for up to 30 s, past the end of a short resumed run.
    socket_->set(zmq::sockopt::reconnect_ivl, 1000);
    // A master that came back elsewhere (a new container or pod, a new address under the same name)
    // can leave a connect to its old address unanswered for two minutes of SYN retries; give up on
    // one after 4 s (three SYNs, at 0, 1 and 3 s) and try again, resolving the name anew.
    socket_->set(zmq::sockopt::connect_timeout, 4000);
    if (!master_key_.empty()) {
      socket_->set(zmq::sockopt::curve_serverkey, master_key_);
      socket_->set(zmq::sockopt::curve_publickey, public_key_);
      socket_->set(zmq::sockopt::curve_secretkey, secret_key_);
    }
    std::random_device entropy;  // routing ids only need to differ, not to be reproducible
    socket_->set(zmq::sockopt::routing_id,
                 "w-" + util::HostName() + "-" + std::to_string(getpid()) + "-" + std::to_string(entropy()));
    socket_->connect(endpoint_);
    welcomed_ = false;
    last_heard_ = Clock::now();
    auto hello = transport::MakeEnvelope();
    auto* h = hello.mutable_hello();
    h->set_build_id(transport::BuildId());
    h->set_default_settings_hash(eval::EvaluatorSettingsHash(options_.surrogate));
    h->set_surrogate(options_.surrogate);
    h->set_capacity(options_.capacity);
    h->set_host(util::HostName());
    h->set_pid(static_cast<std::uint32_t>(getpid()));
    Send(hello);
  }

  void Send(const v1::Envelope& e) {
    socket_->send(transport::Pack(e), zmq::send_flags::dontwait);
    last_sent_ = Clock::now();
  }
  // Any message is a sign of life to the master: heartbeats only when nothing else went out.
  bool BeatDue() const { return Clock::now() - last_sent_ >= interval_; }
  zmq::socket_t& socket() { return *socket_; }
  bool welcomed() const { return welcomed_; }
  void set_welcomed(const v1::Welcome& w) {
    welcomed_ = true;
    interval_ = milliseconds(std::max<std::uint32_t>(w.heartbeat_interval_ms(), 10));
    liveness_ = std::max<std::uint32_t>(w.liveness(), 1);
  }
  void Heard() { last_heard_ = Clock::now(); }
  void Forget() { last_heard_ = Clock::time_point{}; }  // silent from now on
  bool Silent() const { return Clock::now() - last_heard_ > interval_ * liveness_; }
  milliseconds interval() const { return interval_; }

 private:
  zmq::context_t& context_;
  const WorkerOptions& options_;
  std::unique_ptr<zmq::socket_t> socket_;
  std::string endpoint_;
  std::string master_key_, public_key_, secret_key_;
  bool welcomed_ = false;
  milliseconds interval_{1000};
  std::uint32_t liveness_ = 5;
  Clock::time_point last_heard_;
  Clock::time_point last_sent_;
};

// One worker's conversation with its master and its evaluator thread, a handler per event (as the
// broker's): the master's messages, the evaluator's outcomes, heartbeats, silence and reconnection.
class WorkerLoop {
 public:
  WorkerLoop(zmq::context_t& context, const WorkerOptions& options, zmq::socket_t& pipe)
      : options_(options), master_(context, options), pipe_(pipe) {}

  // A worker started before its master waits for the rendezvous file; false if none came.
  bool WaitForEndpoint() {
    const auto started = Clock::now();
    while (master_.Wanted().empty() && !g_signalled) {
      if (std::chrono::duration<double>(Clock::now() - started).count() > options_.max_silence_seconds) {
        spdlog::info("no endpoint in {} after {:.0f} s; stopping", options_.endpoint_file,
                     options_.max_silence_seconds);
        return false;
      }
      std::this_thread::sleep_for(milliseconds(100));
    }
    return true;
  }

  // Until a signal, the master's shutdown or refusal, or its silence past max_silence; the exit code.
  int Run() {
    master_.Open();
    spdlog::info("worker {} connecting to {} (capacity {}){}", getpid(), master_.endpoint(), options_.capacity,
                 options_.surrogate ? "; SURROGATE evaluation, not physics (rehearsals only)" : "");
    last_contact_ = next_attempt_ = Clock::now();
    while (!g_signalled) {
      zmq::pollitem_t items[] = {{master_.socket().handle(), 0, ZMQ_POLLIN, 0}, {pipe_.handle(), 0, ZMQ_POLLIN, 0}};
      try {
        zmq::poll(items, 2, std::min(master_.interval(), milliseconds(100)));
      } catch (const zmq::error_t& e) {
        if (e.num() == EINTR) continue;
        throw;
      }
      if (items[0].revents & ZMQ_POLLIN) OnMasterMessages();
      if (items[1].revents & ZMQ_POLLIN) OnOutcomes();
      if (master_.BeatDue()) {
        auto beat = transport::MakeEnvelope();
        beat.mutable_heartbeat();
        master_.Send(beat);
      }
      if (std::chrono::duration<double>(Clock::now() - last_contact_).count() > options_.max_silence_seconds) {
        spdlog::info("the master has been silent for {:.0f} s; stopping", options_.max_silence_seconds);
        break;
      }
      MaybeReconnect();
    }
    return exit_code_;
  }

 private:
  static constexpr milliseconds kFirstBackoff{1000}, kMaxBackoff{32000};

  void OnMasterMessages() {
    zmq::message_t frame;
    while (!g_signalled && master_.socket().recv(frame, zmq::recv_flags::dontwait)) {
      std::string error;
      auto envelope = transport::Unpack(frame, error);
      if (!envelope || !transport::VersionMismatch(*envelope).empty()) {
        spdlog::warn("dropped a malformed message from the master: {}",
                     envelope ? transport::VersionMismatch(*envelope) : error);
        continue;
      }
      master_.Heard();
      last_contact_ = Clock::now();
      OnMasterMessage(*envelope);
    }
  }

  void OnMasterMessage(const v1::Envelope& envelope) {
    switch (envelope.body_case()) {
      case v1::Envelope::kWelcome:
        OnWelcome(envelope.welcome());
        break;
      case v1::Envelope::kRefuse:
        spdlog::error("the master refused this worker: {}", envelope.refuse().reason());
        exit_code_ = 3;
        g_signalled = true;
        break;
      case v1::Envelope::kTask: {
        const std::string bytes = envelope.task().SerializeAsString();
        pipe_.send(zmq::buffer(bytes), zmq::send_flags::none);
        break;
      }
      case v1::Envelope::kReconnect:
        master_.Open();
        break;
      case v1::Envelope::kRestarting:
        OnRestarting(envelope.restarting());
        break;
      case v1::Envelope::kShutdown:
        spdlog::info("the master asked this worker to stop: {}", envelope.shutdown().reason());
        g_signalled = true;
        break;
      default:
        break;  // heartbeats only refresh liveness
    }
  }

  void OnWelcome(const v1::Welcome& welcome) {
    master_.set_welcomed(welcome);
    backoff_ = kFirstBackoff;
    restarting_ = false;
    next_attempt_ = Clock::now();
    spdlog::info("registered with the master");
    while (!unsent_.empty()) {
      master_.Send(unsent_.front());
      unsent_.pop_front();
    }
  }

  // A resume follows: start the backoff again from kFirstBackoff, a second from now. The backoff still
  // grows: each attempt's socket must live long enough for a CURVE handshake and a welcome from a
  // master that is still restoring its checkpoint on a busy machine (a fixed 1 s cadence never let
  // two of four workers in).
  void OnRestarting(const v1::Restarting& restarting) {
    spdlog::info("the master is restarting ({}); trying again from {} ms until it is back", restarting.reason(),
                 kFirstBackoff.count());
    restarting_ = true;
    backoff_ = kFirstBackoff;
    master_.Forget();
    next_attempt_ = Clock::now() + kFirstBackoff;
  }

  // Outcomes from the evaluator go to the master, or wait for it while it is away.
  void OnOutcomes() {
    zmq::message_t frame;
    while (pipe_.recv(frame, zmq::recv_flags::dontwait)) {
      auto envelope = transport::MakeEnvelope();
      envelope.mutable_outcome()->ParseFromArray(frame.data(), static_cast<int>(frame.size()));
      if (master_.welcomed())
        master_.Send(envelope);
      else
        unsent_.push_back(std::move(envelope));
    }
  }

  void MaybeReconnect() {
    const auto now = Clock::now();
    if (!master_.Silent() || (now < next_attempt_ && !master_.Moved())) return;
    // The master may be restarting from a checkpoint: a pause, not a failure. A fresh socket now,
    // the next one only after the backoff. Meanwhile this one is served as usual: never sleep
    // blind, or a welcome (and tasks) arriving after a partition heals would go unanswered and
    // the master would lose this worker again. A master that moved is followed at once.
    if (restarting_)
      spdlog::info("waiting for the master to restart; reconnecting (next attempt in {} ms)", backoff_.count());
    else
      spdlog::warn("no word from the master for a while; reconnecting (next attempt in {} ms)", backoff_.count());
    master_.Open();
    next_attempt_ = now + backoff_;
    backoff_ = std::min(backoff_ * 2, kMaxBackoff);
  }

  const WorkerOptions& options_;
  MasterConnection master_;
  zmq::socket_t& pipe_;
  std::deque<v1::Envelope> unsent_;  // outcomes finished while the master was away
  Clock::time_point last_contact_;
  milliseconds backoff_ = kFirstBackoff;
  bool restarting_ = false;  // the master said a resume follows (the backoff started again)
  Clock::time_point next_attempt_;
  int exit_code_ = 0;
};

EvaluatorMode EvaluatorModeOf(const WorkerOptions& options) {
  if (options.surrogate) return EvaluatorMode::kSurrogate;
  return options.synthetic ? EvaluatorMode::kSynthetic : EvaluatorMode::kPhysics;
}

}  // namespace

int RunWorker(const WorkerOptions& options) {
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  zmq::context_t context(1);
  zmq::socket_t pipe(context, zmq::socket_type::pair);
  pipe.bind(kEvaluatorPipe);
  std::atomic<bool> stop{false};
  std::thread evaluator([&] { RunEvaluator(context, stop, EvaluatorModeOf(options)); });
  int exit_code = 0;
  {
    WorkerLoop loop(context, options, pipe);
    if (loop.WaitForEndpoint()) exit_code = loop.Run();
  }
  stop = true;
  pipe.send(zmq::message_t(), zmq::send_flags::dontwait);
  evaluator.join();
  return exit_code;
}

}  // namespace evosig::worker
