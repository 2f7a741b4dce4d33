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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"evosig-swarm: many synthetic workers in one process (benchmark)"};
  std::string endpoint_file, master_key_file, key_file, name = "swarm", stop_file;
  int connections = 100, capacity = 2, silent = 0;
  double measure_seconds = 10, detect_wait_seconds = 10;
  bool surrogate = false;
  app.add_option("--endpoint-file", endpoint_file, "The master's rendezvous file")->required();
  app.add_option("--master-key", master_key_file, "CURVE: the master's public key")->required();
  app.add_option("--key", key_file, "CURVE: the workers' secret key (authorized at the master)")->required();
  app.add_option("--connections", connections, "Worker connections to open")->check(CLI::Range(1, 20000));
  app.add_option("--capacity", capacity, "Tasks each connection holds")->check(CLI::Range(1, 64));
  app.add_option("--measure", measure_seconds, "Seconds of steady state to measure after all are welcomed");
  app.add_option("--silent", silent, "Connections that then go silent (to time the master's detection)");
  app.add_option("--detect-wait", detect_wait_seconds, "Seconds to keep the others running after that (at most)");
  app.add_option("--stop-file", stop_file, "End the wait as soon as this file exists (the caller saw the detection)");
  app.add_flag("--surrogate", surrogate, "Answer with the surrogate evaluation (joins only a surrogate run)");
  app.add_option("--name", name, "Host name the connections report (then -INDEX)");
  CLI11_PARSE(app, argc, argv);

  const std::string master_key = evosig::ReadKeyFile(master_key_file);
  const std::string secret = evosig::ReadKeyFile(key_file);
  const std::string public_key = evosig::PublicKeyOf(secret);
  std::string endpoint;
  while ((endpoint = evosig::ReadEndpointFile(endpoint_file)).empty())
    std::this_thread::sleep_for(std::chrono::milliseconds(50));

  zmq::context_t context(1);
  context.set(zmq::ctxopt::max_sockets, connections + 16);
  std::vector<Connection> conns(connections);
  std::vector<zmq::pollitem_t> items(connections);
  const auto started = Clock::now();
  for (int i = 0; i < connections; ++i) {
    auto& c = conns[i];
    c.socket = std::make_unique<zmq::socket_t>(context, zmq::socket_type::dealer);
    c.socket->set(zmq::sockopt::linger, 0);
    c.socket->set(zmq::sockopt::curve_serverkey, master_key);
    c.socket->set(zmq::sockopt::curve_publickey, public_key);
    c.socket->set(zmq::sockopt::curve_secretkey, secret);
    c.socket->set(zmq::sockopt::routing_id, name + "-" + std::to_string(getpid()) + "-" + std::to_string(i));
    c.socket->connect(endpoint);
    auto hello = evosig::MakeEnvelope();
    auto* h = hello.mutable_hello();
    h->set_build_id(evosig::BuildId());
    h->set_default_settings_hash(evosig::EvaluatorSettingsHash(surrogate));
    h->set_surrogate(surrogate);
    h->set_capacity(capacity);
    h->set_host(name + "-" + std::to_string(i));
    h->set_pid(static_cast<std::uint32_t>(getpid()));
    c.socket->send(evosig::Pack(hello), zmq::send_flags::dontwait);
    items[i] = {c.socket->handle(), 0, ZMQ_POLLIN, 0};
  }

  auto beat = evosig::MakeEnvelope();
  beat.mutable_heartbeat();
  zmq::message_t beat_frame = evosig::Pack(beat);
  std::chrono::milliseconds interval(1000);
  Counters counters, at_measure_start;
  int welcomed = 0;
  double connect_seconds = -1, silenced_at = 0;
  Clock::time_point measure_start, measure_end, silence_end;
  enum class Phase { kConnecting, kMeasuring, kDetecting, kDone } phase = Phase::kConnecting;
  auto last_timer_scan = Clock::now();

  while (phase != Phase::kDone) {
    zmq::poll(items.data(), items.size(), std::chrono::milliseconds(20));
    const auto now = Clock::now();
    for (int i = 0; i < connections; ++i) {
      if (!(items[i].revents & ZMQ_POLLIN)) continue;
      auto& c = conns[i];
      zmq::message_t frame;
      while (c.socket->recv(frame, zmq::recv_flags::dontwait)) {
        std::string error;
        auto envelope = evosig::Unpack(frame, error);
        if (!envelope) continue;
        switch (envelope->body_case()) {
          case evosig::v1::Envelope::kWelcome:
            if (!c.welcomed) ++welcomed;
            c.welcomed = true;
            interval = std::chrono::milliseconds(envelope->welcome().heartbeat_interval_ms());
            c.last_beat = now;
            break;
          case evosig::v1::Envelope::kHeartbeat:
            ++counters.heartbeats_in;
            break;
          case evosig::v1::Envelope::kTask: {
            const auto& task = envelope->task();
            auto outcome = evosig::MakeEnvelope();
            if (surrogate) {
              try {
                *outcome.mutable_outcome()->mutable_result() = evosig::SurrogateEvaluate(task);
              } catch (const std::exception& e) {
                outcome.mutable_outcome()->mutable_failure()->set_task_id(task.task_id());
                outcome.mutable_outcome()->mutable_failure()->set_message(e.what());
              }
            } else {
              auto* r = outcome.mutable_outcome()->mutable_result();
              r->set_task_id(task.task_id());
              const int rows = evosig::ControlSteps(task.settings());
              r->set_contact_rows(rows);
              r->set_contact_legs(6);
              r->set_contacts(std::string(evosig::PackedBytes(static_cast<std::size_t>(rows) * 6), '\0'));
              r->set_y(0.01 * static_cast<double>(task.seed() % 100));
              r->set_forward_displacement(r->y());
            }
            c.socket->send(evosig::Pack(outcome), zmq::send_flags::dontwait);
            c.last_beat = now;  // any message counts as a sign of life
            ++counters.answered;
            break;
          }
          case evosig::v1::Envelope::kShutdown:
          case evosig::v1::Envelope::kRefuse:
            std::fprintf(stderr, "connection %d: %s\n", i, envelope->DebugString().c_str());
            phase = Phase::kDone;
            break;
          default:
            ++counters.other_in;
            break;
        }
      }
    }
    // Heartbeats: one scan every tenth of an interval, not per message.
    if (now - last_timer_scan >= interval / 10) {
      last_timer_scan = now;
      for (auto& c : conns) {
        if (!c.welcomed || c.silent || now - c.last_beat < interval) continue;
        zmq::message_t copy;
        copy.copy(beat_frame);
        c.socket->send(copy, zmq::send_flags::dontwait);
        c.last_beat = now;
        ++counters.heartbeats_out;
      }
    }
    if (phase == Phase::kConnecting && welcomed == connections) {
      connect_seconds = std::chrono::duration<double>(now - started).count();
      phase = Phase::kMeasuring;
      measure_start = now;
      at_measure_start = counters;
    } else if (phase == Phase::kMeasuring && now - measure_start >= std::chrono::duration<double>(measure_seconds)) {
      measure_end = now;
      const Counters at_end = counters;
      const double span = std::chrono::duration<double>(measure_end - measure_start).count();
      std::printf(
          "{\"connections\": %d, \"capacity\": %d, \"connect_seconds\": %.3f, \"measure_seconds\": %.3f, "
          "\"answered_per_second\": %.1f, \"heartbeats_in_per_second\": %.1f, \"heartbeats_out_per_second\": %.1f",
          connections, capacity, connect_seconds, span, (at_end.answered - at_measure_start.answered) / span,
          (at_end.heartbeats_in - at_measure_start.heartbeats_in) / span,
          (at_end.heartbeats_out - at_measure_start.heartbeats_out) / span);
      std::fflush(stdout);
      // The first `silent` connections freeze: they stop reading and writing, sockets stay open.
      silenced_at = WallSeconds();
      for (int i = 0; i < std::min(silent, connections); ++i) {
        conns[i].silent = true;
        items[i].events = 0;
      }
      silence_end = now + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(silent > 0 ? detect_wait_seconds : 0));
      phase = Phase::kDetecting;
    } else if (phase == Phase::kDetecting &&
               (now >= silence_end || (!stop_file.empty() && access(stop_file.c_str(), F_OK) == 0))) {
      phase = Phase::kDone;
    }
  }
  std::printf(", \"silent\": %d, \"silenced_at_epoch\": %.3f, \"ended_at_epoch\": %.3f}\n", silent, silenced_at,
              WallSeconds());
  return 0;
}
