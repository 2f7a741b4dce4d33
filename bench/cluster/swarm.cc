// evosig-swarm: many synthetic workers in one process, for measuring one master at scale.
//
// Each connection is a real worker as far as the master can tell: its own DEALER socket and
// routing id, the real CURVE handshake with a real key, Hello/Welcome, heartbeats both ways, and an
// outcome for every task. Only the evaluation is fake: a plausible living result at once (as
// `evosig-worker --synthetic`), or with --surrogate the surrogate evaluation (common/eval/surrogate.h,
// as `evosig-worker --surrogate`: it joins only a surrogate run). One zmq poll loop serves every socket.
//
// Prints one JSON object: how long until every connection was welcomed, tasks answered per second
// over the measuring window, heartbeats in and out per second, and when the --silent connections
// stopped (wall clock), so a script can compare with when the master declared them lost.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>
#include <zmq.hpp>

#include "common/eval/surrogate.h"
#include "common/sim/settings.h"
#include "common/transport/curve_keys.h"
#include "common/transport/endpoint_file.h"
#include "common/transport/protocol.h"
#include "common/util/contact_bits.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Connection {
  std::unique_ptr<zmq::socket_t> socket;
  bool welcomed = false;
  bool silent = false;  // stopped: neither reads nor writes, like a frozen worker
  Clock::time_point last_beat;
};

struct Counters {
  std::uint64_t answered = 0, heartbeats_in = 0, heartbeats_out = 0, other_in = 0;
};

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

struct Options {
  std::string endpoint_file, master_key_file, key_file, name = "swarm", stop_file;
  int connections = 100, capacity = 2, silent = 0;
  double measure_seconds = 10, detect_wait_seconds = 10;
  bool surrogate = false;
};

// The swarm's life in phases: connecting (until every connection is welcomed), measuring (the
// steady state for measure_seconds), detecting (the silent ones frozen, the rest serving until
// detect_wait_seconds or the stop file), done.
class Swarm {
 public:
  // Reads the keys at once, so a wrong path is reported before the master is waited for.
  explicit Swarm(const Options& o)
      : o_(o),
        master_key_(evosig::transport::ReadKeyFile(o.master_key_file)),
        secret_(evosig::transport::ReadKeyFile(o.key_file)),
        public_key_(evosig::transport::PublicKeyOf(secret_)),
        conns_(o.connections),
        items_(o.connections) {
    context_.set(zmq::ctxopt::max_sockets, o.connections + 16);
    auto beat = evosig::transport::MakeEnvelope();
    beat.mutable_heartbeat();
    beat_frame_ = evosig::transport::Pack(beat);
  }

  void Open(const std::string& endpoint) {
    started_ = Clock::now();
    for (int i = 0; i < o_.connections; ++i) {
      auto& c = conns_[i];
      c.socket = std::make_unique<zmq::socket_t>(context_, zmq::socket_type::dealer);
      c.socket->set(zmq::sockopt::linger, 0);
      c.socket->set(zmq::sockopt::curve_serverkey, master_key_);
      c.socket->set(zmq::sockopt::curve_publickey, public_key_);
      c.socket->set(zmq::sockopt::curve_secretkey, secret_);
      c.socket->set(zmq::sockopt::routing_id, o_.name + "-" + std::to_string(getpid()) + "-" + std::to_string(i));
      c.socket->connect(endpoint);
      auto hello = evosig::transport::MakeEnvelope();
      auto* h = hello.mutable_hello();
      h->set_build_id(evosig::transport::BuildId());
      h->set_default_settings_hash(evosig::eval::EvaluatorSettingsHash(o_.surrogate));
      h->set_surrogate(o_.surrogate);
      h->set_capacity(o_.capacity);
      h->set_host(o_.name + "-" + std::to_string(i));
      h->set_pid(static_cast<std::uint32_t>(getpid()));
      c.socket->send(evosig::transport::Pack(hello), zmq::send_flags::dontwait);
      items_[i] = {c.socket->handle(), 0, ZMQ_POLLIN, 0};
    }
  }

  void Run() {
    while (phase_ != Phase::kDone) {
      zmq::poll(items_.data(), items_.size(), std::chrono::milliseconds(20));
      const auto now = Clock::now();
      for (int i = 0; i < o_.connections; ++i)
        if (items_[i].revents & ZMQ_POLLIN) Serve(i, now);
      // Heartbeats: one scan every tenth of an interval, not per message.
      if (now - last_timer_scan_ >= interval_ / 10) SendHeartbeats(now);
      Advance(now);
    }
    std::printf(", \"silent\": %d, \"silenced_at_epoch\": %.3f, \"ended_at_epoch\": %.3f}\n", o_.silent, silenced_at_,
                WallSeconds());
  }

 private:
  enum class Phase { kConnecting, kMeasuring, kDetecting, kDone };

  void Serve(int i, Clock::time_point now) {
    auto& c = conns_[i];
    zmq::message_t frame;
    while (c.socket->recv(frame, zmq::recv_flags::dontwait)) {
      std::string error;
      auto envelope = evosig::transport::Unpack(frame, error);
      if (!envelope) continue;
      switch (envelope->body_case()) {
        case evosig::v1::Envelope::kWelcome:
          if (!c.welcomed) ++welcomed_;
          c.welcomed = true;
          interval_ = std::chrono::milliseconds(envelope->welcome().heartbeat_interval_ms());
          c.last_beat = now;
          break;
        case evosig::v1::Envelope::kHeartbeat:
          ++counters_.heartbeats_in;
          break;
        case evosig::v1::Envelope::kTask:
          c.socket->send(evosig::transport::Pack(OutcomeOf(envelope->task())), zmq::send_flags::dontwait);
          c.last_beat = now;  // any message counts as a sign of life
          ++counters_.answered;
          break;
        case evosig::v1::Envelope::kShutdown:
        case evosig::v1::Envelope::kRefuse:
          std::fprintf(stderr, "connection %d: %s\n", i, envelope->DebugString().c_str());
          phase_ = Phase::kDone;
          break;
        default:
          ++counters_.other_in;
          break;
      }
    }
  }

  // The surrogate evaluation, or a plausible living result at once.
  evosig::v1::Envelope OutcomeOf(const evosig::v1::EvaluationTask& task) const {
    auto outcome = evosig::transport::MakeEnvelope();
    if (o_.surrogate) {
      try {
        *outcome.mutable_outcome()->mutable_result() = evosig::eval::SurrogateEvaluate(task);
      } catch (const std::exception& e) {
        outcome.mutable_outcome()->mutable_failure()->set_task_id(task.task_id());
        outcome.mutable_outcome()->mutable_failure()->set_message(e.what());
      }
      return outcome;
    }
    auto* r = outcome.mutable_outcome()->mutable_result();
    r->set_task_id(task.task_id());
    const int rows = evosig::sim::ControlSteps(task.settings());
    r->set_contact_rows(rows);
    r->set_contact_legs(6);
    r->set_contacts(std::string(evosig::util::PackedBytes(static_cast<std::size_t>(rows) * 6), '\0'));
    r->set_y(0.01 * static_cast<double>(task.seed() % 100));
    r->set_forward_displacement(r->y());
    return outcome;
  }

  void SendHeartbeats(Clock::time_point now) {
    last_timer_scan_ = now;
    for (auto& c : conns_) {
      if (!c.welcomed || c.silent || now - c.last_beat < interval_) continue;
      zmq::message_t copy;
      copy.copy(beat_frame_);
      c.socket->send(copy, zmq::send_flags::dontwait);
      c.last_beat = now;
      ++counters_.heartbeats_out;
    }
  }

  void Advance(Clock::time_point now) {
    if (phase_ == Phase::kConnecting && welcomed_ == o_.connections) {
      connect_seconds_ = std::chrono::duration<double>(now - started_).count();
      phase_ = Phase::kMeasuring;
      measure_start_ = now;
      at_measure_start_ = counters_;
    } else if (phase_ == Phase::kMeasuring &&
               now - measure_start_ >= std::chrono::duration<double>(o_.measure_seconds)) {
      PrintMeasurement(now);
      Silence(now);
      phase_ = Phase::kDetecting;
    } else if (phase_ == Phase::kDetecting &&
               (now >= silence_end_ || (!o_.stop_file.empty() && access(o_.stop_file.c_str(), F_OK) == 0))) {
      phase_ = Phase::kDone;
    }
  }

  void PrintMeasurement(Clock::time_point now) const {
    const double span = std::chrono::duration<double>(now - measure_start_).count();
    std::printf(
        "{\"connections\": %d, \"capacity\": %d, \"connect_seconds\": %.3f, \"measure_seconds\": %.3f, "
        "\"answered_per_second\": %.1f, \"heartbeats_in_per_second\": %.1f, \"heartbeats_out_per_second\": %.1f",
        o_.connections, o_.capacity, connect_seconds_, span, (counters_.answered - at_measure_start_.answered) / span,
        (counters_.heartbeats_in - at_measure_start_.heartbeats_in) / span,
        (counters_.heartbeats_out - at_measure_start_.heartbeats_out) / span);
    std::fflush(stdout);
  }

  // The first `silent` connections freeze: they stop reading and writing, sockets stay open.
  void Silence(Clock::time_point now) {
    silenced_at_ = WallSeconds();
    for (int i = 0; i < std::min(o_.silent, o_.connections); ++i) {
      conns_[i].silent = true;
      items_[i].events = 0;
    }
    silence_end_ = now + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(o_.silent > 0 ? o_.detect_wait_seconds : 0));
  }

  const Options& o_;
  const std::string master_key_, secret_, public_key_;
  zmq::context_t context_{1};
  std::vector<Connection> conns_;
  std::vector<zmq::pollitem_t> items_;
  zmq::message_t beat_frame_;
  std::chrono::milliseconds interval_{1000};
  Counters counters_, at_measure_start_;
  int welcomed_ = 0;
  double connect_seconds_ = -1, silenced_at_ = 0;
  Clock::time_point started_, measure_start_, silence_end_, last_timer_scan_ = Clock::now();
  Phase phase_ = Phase::kConnecting;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"evosig-swarm: many synthetic workers in one process (benchmark)"};
  Options o;
  app.add_option("--endpoint-file", o.endpoint_file, "The master's rendezvous file")->required();
  app.add_option("--master-key", o.master_key_file, "CURVE: the master's public key")->required();
  app.add_option("--key", o.key_file, "CURVE: the workers' secret key (authorized at the master)")->required();
  app.add_option("--connections", o.connections, "Worker connections to open")->check(CLI::Range(1, 20000));
  app.add_option("--capacity", o.capacity, "Tasks each connection holds")->check(CLI::Range(1, 64));
  app.add_option("--measure", o.measure_seconds, "Seconds of steady state to measure after all are welcomed");
  app.add_option("--silent", o.silent, "Connections that then go silent (to time the master's detection)");
  app.add_option("--detect-wait", o.detect_wait_seconds, "Seconds to keep the others running after that (at most)");
  app.add_option("--stop-file", o.stop_file, "End the wait as soon as this file exists (the caller saw the detection)");
  app.add_flag("--surrogate", o.surrogate, "Answer with the surrogate evaluation (joins only a surrogate run)");
  app.add_option("--name", o.name, "Host name the connections report (then -INDEX)");
  CLI11_PARSE(app, argc, argv);

  Swarm swarm(o);
  std::string endpoint;
  while ((endpoint = evosig::transport::ReadEndpointFile(o.endpoint_file)).empty())
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  swarm.Open(endpoint);
  swarm.Run();
  return 0;
}
