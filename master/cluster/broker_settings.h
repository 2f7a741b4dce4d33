// The broker's settings, apart from the broker so that the presets (master/config) can take their
// defaults from here without knowing sockets: each number is written once.
#pragma once

#include <cstdint>
#include <string>

namespace evosig::cluster {

// A loopback bind on an ephemeral port: the default for a master with local workers only.
inline constexpr const char* kLoopbackEphemeralBind = "tcp://127.0.0.1:0";

struct BrokerSettings {
  std::string bind = kLoopbackEphemeralBind;  // port 0: an ephemeral port, see Broker::endpoint()
  std::uint32_t heartbeat_interval_ms = 1000;
  std::uint32_t liveness = 5;         // missed heartbeats before a worker is forgotten
  double task_timeout_seconds = 300;  // a task not answered by then is sent again
  std::uint32_t max_attempts = 3;     // failures before a task completes as failed
  // Workers a task may be lost with (forgotten while holding it) before it completes as failed. Not
  // counted as failures: an outage or a preemption loses every task in flight and must not change a
  // result; only a task that keeps killing its workers ends here.
  std::uint32_t max_losses = 20;
  std::string expected_build_id;             // empty: accept any build
  std::uint64_t expected_settings_hash = 0;  // 0: accept any
  // A surrogate run (common/eval/surrogate.h): only surrogate workers join it (their settings hash
  // differs too); named in the refusal so neither kind is taken for the other.
  bool surrogate = false;
  // Z85 CURVE secret key: the socket is a CURVE server and a ZapAuthenticator (zap_authenticator.h)
  // must already serve the context. Empty: no encryption or authentication.
  std::string curve_secret_key;
};

}  // namespace evosig::cluster
