#include "master/cluster/broker.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "common/sim/settings.h"
#include "common/transport/protocol.h"
#include "common/util/contact_bits.h"
#include "master/cluster/bind_address.h"

namespace evosig::cluster {

namespace {

std::string Printable(const std::string& identity) {
  std::string out;
  for (unsigned char c : identity) out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  return out.substr(0, 80);
}

// A result must describe the task it answers; anything else is the worker's failure.
std::string CheckResult(const v1::EvaluationTask& task, const v1::EvaluationResult& r) {
  const std::uint32_t rows = static_cast<std::uint32_t>(sim::ControlSteps(task.settings()));
  if (r.contact_rows() != rows || r.contact_legs() != 6)
    return "result has a " + std::to_string(r.contact_rows()) + "x" + std::to_string(r.contact_legs()) +
           " contact matrix, expected " + std::to_string(rows) + "x6";
  if (r.contacts().size() != util::PackedBytes(static_cast<std::size_t>(rows) * 6))
    return "result's contact bytes have the wrong length";
  if (!r.dead() && !(std::isfinite(r.x()) && std::isfinite(r.y()) && std::isfinite(r.angle_degrees())))
    return "a living result with a non-finite position";
  return {};
}

}  // namespace

Broker::Broker(zmq::context_t& context, BrokerSettings settings)
    : settings_(std::move(settings)), socket_(context, zmq::socket_type::router) {
  socket_.set(zmq::sockopt::linger, 0);
  socket_.set(zmq::sockopt::router_mandatory, 1);
  socket_.set(zmq::sockopt::maxmsgsize, transport::kMaxMessageBytes);
  socket_.set(zmq::sockopt::sndhwm, 0);
  socket_.set(zmq::sockopt::rcvhwm, 0);
  // Thousands of workers connect at once when a master starts or comes back; with ZeroMQ's default
  // listen backlog of 100 the kernel drops the other SYNs and those workers wait for TCP's
  // retransmissions (1, 3, 7, 15 s...): 2,000 workers took 32 s to connect instead of 2.
  socket_.set(zmq::sockopt::backlog, 4096);
  if (!settings_.curve_secret_key.empty()) {
    socket_.set(zmq::sockopt::curve_server, 1);
    socket_.set(zmq::sockopt::curve_secretkey, settings_.curve_secret_key);
    socket_.set(zmq::sockopt::zap_domain, "evosig");
  }
  socket_.bind(settings_.bind);
  endpoint_ = AdvertisedEndpoint(socket_.get(zmq::sockopt::last_endpoint));
}

Broker::~Broker() = default;

std::vector<WorkerView> Broker::Workers() const {
  std::vector<WorkerView> views;
  const auto now = Clock::now();
  for (const auto& [identity, w] : workers_)
    views.push_back(
        {w.description, w.capacity, w.in_flight.size(), std::chrono::duration<double>(now - w.last_heard).count()});
  return views;
}

void Broker::Submit(v1::EvaluationTask task) {
  const std::uint64_t id = task.task_id();
  Task entry;
  entry.task = std::move(task);
  tasks_.emplace(id, std::move(entry));
  queue_.push_back(id);
}

std::vector<CompletedTask> Broker::Poll(std::chrono::milliseconds timeout) {
  std::vector<CompletedTask> done = std::move(undelivered_);
  undelivered_.clear();
  const auto until = Clock::now() + timeout;
  do {
    Dispatch();
    const auto remaining = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
    const auto wait =
        std::clamp(remaining, std::chrono::milliseconds(0), std::chrono::milliseconds(settings_.heartbeat_interval_ms));
    zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
    try {
      zmq::poll(&item, 1, wait);
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) throw;
      break;  // a signal: let the caller look at it
    }
    if (item.revents & ZMQ_POLLIN) Receive(done);
    Maintain(done);
  } while (done.empty() && Clock::now() < until);
  Dispatch();
  done.insert(done.end(), std::make_move_iterator(undelivered_.begin()), std::make_move_iterator(undelivered_.end()));
  undelivered_.clear();
  return done;
}

void Broker::Receive(std::vector<CompletedTask>& done) {
  for (int budget = 0; budget < 10000; ++budget) {
    zmq::message_t identity;
    if (!socket_.recv(identity, zmq::recv_flags::dontwait)) return;
    std::vector<zmq::message_t> parts;
    while (socket_.get(zmq::sockopt::rcvmore)) {
      zmq::message_t part;
      (void)socket_.recv(part, zmq::recv_flags::none);
      parts.push_back(std::move(part));
    }
    const std::string who = identity.to_string();
    if (parts.size() != 1) {
      ++stats_.malformed;
      spdlog::warn("dropped a message of {} frames from {}", parts.size() + 1, Printable(who));
      continue;
    }
    Handle(who, parts[0], done);
  }
}

void Broker::Handle(const std::string& identity, const zmq::message_t& frame, std::vector<CompletedTask>& done) {
  std::string error;
  auto envelope = transport::Unpack(frame, error);
  if (!envelope) {
    ++stats_.malformed;
    spdlog::warn("dropped a malformed message from {}: {}", Printable(identity), error);
    return;
  }
  if (envelope->has_hello()) return OnHello(identity, *envelope);
  if (const std::string mismatch = transport::VersionMismatch(*envelope); !mismatch.empty()) {
    ++stats_.malformed;
    spdlog::warn("dropped a message from {}: {}", Printable(identity), mismatch);
    return;
  }
  auto worker = workers_.find(identity);
  if (worker != workers_.end()) worker->second.last_heard = Clock::now();
  switch (envelope->body_case()) {
    case v1::Envelope::kHeartbeat:
      break;
    case v1::Envelope::kOutcome:
      OnOutcome(identity, *envelope->mutable_outcome(), done);
      break;
    default:
      ++stats_.malformed;
      spdlog::warn("dropped an unexpected {} from {}",
                   envelope->GetDescriptor()->FindFieldByNumber(envelope->body_case())->name(), Printable(identity));
      return;
  }
  if (worker == workers_.end()) {
    // A worker we forgot (it was frozen, or we restarted): have it register again.
    auto reconnect = transport::MakeEnvelope();
    reconnect.mutable_reconnect();
    SendTo(identity, reconnect);
  }
}

std::size_t Broker::worker_slots() const {
  std::size_t slots = 0;
  for (const auto& [identity, worker] : workers_) slots += worker.capacity;
  return slots;
}

void Broker::OnHello(const std::string& identity, const v1::Envelope& envelope) {
  const v1::Hello& hello = envelope.hello();
  std::string reason = transport::VersionMismatch(envelope);
  if (reason.empty() && !settings_.expected_build_id.empty() && hello.build_id() != settings_.expected_build_id)
    reason = "worker build " + hello.build_id() + " differs from the master's build " + settings_.expected_build_id;
  if (reason.empty() && settings_.expected_settings_hash != 0 && hello.surrogate() != settings_.surrogate)
    reason = settings_.surrogate
                 ? "this is a surrogate run (a rehearsal): only workers started with --surrogate join it"
                 : "a surrogate worker (--surrogate) cannot join a physics run";
  if (reason.empty() && settings_.expected_settings_hash != 0 &&
      hello.default_settings_hash() != settings_.expected_settings_hash)
    reason = "worker's default simulation settings differ from the master's";
  if (!reason.empty()) {
    ++stats_.refused;
    spdlog::warn("refused worker {} (pid {} on {}): {}", Printable(identity), hello.pid(), hello.host(), reason);
    auto refuse = transport::MakeEnvelope();
    refuse.mutable_refuse()->set_reason(reason);
    SendTo(identity, refuse);
    return;
  }
  if (workers_.count(identity)) Forget(identity, "said hello again", undelivered_);
  Worker& w = workers_[identity];
  w.capacity = std::clamp<std::uint32_t>(hello.capacity(), 1, 64);
  w.last_heard = Clock::now();
  w.description = hello.host() + ":" + std::to_string(hello.pid());
  MarkReady(identity, w);
  spdlog::info("worker {} joined (capacity {}); {} connected", w.description, w.capacity, workers_.size());
  auto welcome = transport::MakeEnvelope();
  welcome.mutable_welcome()->set_heartbeat_interval_ms(settings_.heartbeat_interval_ms);
  welcome.mutable_welcome()->set_liveness(settings_.liveness);
  SendTo(identity, welcome);
}

void Broker::OnOutcome(const std::string& identity, v1::TaskOutcome& outcome, std::vector<CompletedTask>& done) {
  const std::uint64_t id = outcome.has_result() ? outcome.result().task_id() : outcome.failure().task_id();
  auto it = tasks_.find(id);
  if (it == tasks_.end() ||
      std::find(it->second.sent_to.begin(), it->second.sent_to.end(), identity) == it->second.sent_to.end()) {
    ++stats_.duplicates;  // late, duplicate, or for a task this worker was never given
    return;
  }
  Release(identity, id);
  if (it->second.worker == identity) it->second.worker.clear();
  std::string failure;
  if (outcome.has_result())
    failure = CheckResult(it->second.task, outcome.result());
  else
    failure = outcome.failure().message().empty() ? "the worker reported a failure" : outcome.failure().message();
  if (!failure.empty()) {
    const auto w = workers_.find(identity);
    Fail(id, (w != workers_.end() ? w->second.description : Printable(identity)) + ": " + failure, done);
    return;
  }
  CompletedTask c;
  c.task_id = id;
  c.ok = true;
  c.result = std::move(*outcome.mutable_result());  // moved, not copied: it goes on to the job
  done.push_back(std::move(c));
  tasks_.erase(it);
}

void Broker::Fail(std::uint64_t task_id, const std::string& why, std::vector<CompletedTask>& done) {
  auto it = tasks_.find(task_id);
  if (it == tasks_.end()) return;
  Task& t = it->second;
  ++t.failures;
  t.last_failure = why;
  if (!t.worker.empty()) {
    Release(t.worker, task_id);
    t.worker.clear();
  }
  if (t.failures >= settings_.max_attempts) {
    spdlog::warn("task {} failed {} times; recorded as failed: {}", task_id, t.failures, why);
    CompletedTask c;
    c.task_id = task_id;
    c.failure = "failed on " + std::to_string(t.failures) + " attempts; last: " + why;
    done.push_back(std::move(c));
    tasks_.erase(it);
    return;
  }
  ++stats_.resent;
  queue_.push_front(task_id);  // first in line: its run is waiting for it
}

void Broker::Release(const std::string& identity, std::uint64_t task_id) {
  auto w = workers_.find(identity);
  if (w == workers_.end()) return;
  auto& f = w->second.in_flight;
  f.erase(std::remove(f.begin(), f.end(), task_id), f.end());
  MarkReady(identity, w->second);
}

void Broker::MarkReady(const std::string& identity, Worker& worker) {
  if (worker.ready || worker.in_flight.size() >= worker.capacity) return;
  worker.ready = true;
  ready_.push_back(identity);
}

bool Broker::SendTo(const std::string& identity, const v1::Envelope& envelope) {
  try {
    socket_.send(zmq::buffer(identity), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
    socket_.send(transport::Pack(envelope), zmq::send_flags::dontwait);
    if (auto w = workers_.find(identity); w != workers_.end()) w->second.last_sent = Clock::now();
    return true;
  } catch (const zmq::error_t& e) {
    // router_mandatory: the peer is gone (EHOSTUNREACH) or cannot take more (EAGAIN).
    spdlog::debug("could not send to {}: {}", Printable(identity), e.what());
    return false;
  }
}

void Broker::Dispatch() {
  // One task per ready worker per turn (round robin); only workers with spare credit are visited.
  while (!queue_.empty() && !ready_.empty()) {
    const std::string identity = std::move(ready_.front());
    ready_.pop_front();
    auto w = workers_.find(identity);
    if (w == workers_.end()) continue;  // forgotten since it became ready
    w->second.ready = false;
    if (w->second.in_flight.size() >= w->second.capacity) continue;
    const std::uint64_t id = queue_.front();
    queue_.pop_front();
    auto t = tasks_.find(id);
    if (t == tasks_.end()) {  // completed meanwhile
      MarkReady(identity, w->second);
      continue;
    }
    // The task is lent to the envelope, not copied: a deep copy of every genome was a fifth of the
    // master's time at 2,000 workers (malloc, protobuf merge and destroy).
    auto envelope = transport::MakeEnvelope();
    envelope.unsafe_arena_set_allocated_task(&t->second.task);
    bool sent = false;
    {
      struct GiveBack {  // even if sending throws: the envelope must not delete what it borrowed
        v1::Envelope& e;
        ~GiveBack() { e.unsafe_arena_release_task(); }
      } give_back{envelope};
      sent = SendTo(identity, envelope);
    }
    if (!sent) {
      queue_.push_front(id);
      Forget(identity, "unreachable", undelivered_);  // Poll hands on what this completes
      continue;
    }
    t->second.worker = identity;
    t->second.sent_to.push_back(identity);
    t->second.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(settings_.task_timeout_seconds));
    w->second.in_flight.push_back(id);
    MarkReady(identity, w->second);
  }
}

void Broker::Maintain(std::vector<CompletedTask>& done) {
  const auto now = Clock::now();
  const auto interval = std::chrono::milliseconds(settings_.heartbeat_interval_ms);
  // The scans below visit every worker and every task in flight: not after every message (at tens
  // of thousands of results a second), but a few times per heartbeat interval.
  if (now - last_scan_ < std::min(interval / 4, std::chrono::milliseconds(100))) return;
  last_scan_ = now;
  std::vector<std::string> silent;
  for (const auto& [identity, worker] : workers_) {
    if (now - worker.last_heard > interval * settings_.liveness) {
      silent.push_back(identity);
      continue;
    }
    // A worker that was sent a task within the interval has heard from us: no heartbeat needed.
    if (now - worker.last_sent >= interval) {
      auto envelope = transport::MakeEnvelope();
      envelope.mutable_heartbeat();
      SendTo(identity, envelope);
    }
  }
  for (const auto& identity : silent) Forget(identity, "silent past its liveness", done);
  // Only tasks held by a worker have a deadline: visit the workers' in-flight lists, not every
  // outstanding task. With 300,000 signature tasks queued at once (a paper-width run) the scan of
  // every task was 44 % of the master's time (perf, bench/scale rehearsal).
  std::vector<std::uint64_t> overdue;
  for (const auto& [identity, worker] : workers_)
    for (std::uint64_t id : worker.in_flight) {
      const auto task = tasks_.find(id);
      if (task != tasks_.end() && task->second.worker == identity && now > task->second.deadline) overdue.push_back(id);
    }
  std::sort(overdue.begin(), overdue.end());
  for (std::uint64_t id : overdue)
    Fail(id, "no answer within " + std::to_string(settings_.task_timeout_seconds) + " s", done);
}

void Broker::Forget(const std::string& identity, const std::string& why, std::vector<CompletedTask>& done) {
  auto w = workers_.find(identity);
  if (w == workers_.end()) return;
  const std::vector<std::uint64_t> held = w->second.in_flight;
  spdlog::warn("lost worker {} ({}); {} task(s) to send again", w->second.description, why, held.size());
  const std::string description = w->second.description;
  workers_.erase(w);
  ++stats_.workers_lost;
  for (std::uint64_t id : held) {
    auto t = tasks_.find(id);
    if (t == tasks_.end()) continue;
    t->second.worker.clear();
    if (++t->second.losses < settings_.max_losses) {
      ++stats_.resent;
      queue_.push_front(id);  // first in line: its run is waiting for it
      continue;
    }
    // It has taken down every worker it was given: most likely it crashes them.
    t->second.failures = settings_.max_attempts - 1;
    Fail(id, "lost with " + std::to_string(t->second.losses) + " workers; last: " + description + " " + why, done);
  }
}

void Broker::ShutdownWorkers(const std::string& reason) {
  auto shutdown = transport::MakeEnvelope();
  shutdown.mutable_shutdown()->set_reason(reason);
  SendToEveryWorkerBeforeClosing(shutdown);
}

void Broker::TellWorkersRestarting(const std::string& reason) {
  auto restarting = transport::MakeEnvelope();
  restarting.mutable_restarting()->set_reason(reason);
  SendToEveryWorkerBeforeClosing(restarting);
}

// The master exits soon after these last words: a linger lets the socket deliver them (bounded, so
// a worker that vanished cannot hold the exit up).
void Broker::SendToEveryWorkerBeforeClosing(const v1::Envelope& envelope) {
  for (const auto& [identity, worker] : workers_) SendTo(identity, envelope);
  socket_.set(zmq::sockopt::linger, 2000);
}

}  // namespace evosig::cluster
