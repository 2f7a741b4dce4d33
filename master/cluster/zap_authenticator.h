// The ZAP handler (ZeroMQ RFC 27) behind a CURVE server socket: a worker's connection is accepted
// only if its public key is listed in the authorized directory (one *.pub file per worker). The
// directory is read again when an unknown key knocks, so workers can be authorized while a run
// goes on.
#pragma once

#include <atomic>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <zmq.hpp>

namespace evosig::cluster {

class ZapAuthenticator {
 public:
  // Binds inproc://zeromq.zap.01 on `context`; must exist before the server socket binds.
  ZapAuthenticator(zmq::context_t& context, std::filesystem::path authorized_dir);
  ~ZapAuthenticator();
  ZapAuthenticator(const ZapAuthenticator&) = delete;
  ZapAuthenticator& operator=(const ZapAuthenticator&) = delete;

 private:
  void Serve();
  bool Authorized(const std::string& z85_key);
  void Reload();

  zmq::socket_t socket_;
  std::filesystem::path dir_;
  std::set<std::string> keys_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace evosig::cluster
