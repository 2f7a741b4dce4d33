#include "master/cluster/zap_authenticator.h"

#include <spdlog/spdlog.h>
#include <zmq.h>

#include <vector>

#include "common/transport/curve_keys.h"

namespace evosig::cluster {

ZapAuthenticator::ZapAuthenticator(zmq::context_t& context, std::filesystem::path authorized_dir)
    : socket_(context, zmq::socket_type::rep), dir_(std::move(authorized_dir)) {
  socket_.set(zmq::sockopt::linger, 0);
  socket_.bind("inproc://zeromq.zap.01");
  Reload();
  thread_ = std::thread([this] { Serve(); });
}

ZapAuthenticator::~ZapAuthenticator() {
  stop_ = true;
  thread_.join();
}

void ZapAuthenticator::Reload() {
  keys_.clear();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir_, ec)) return;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    if (entry.path().extension() != ".pub") continue;
    try {
      keys_.insert(transport::ReadKeyFile(entry.path()));
    } catch (const transport::KeyError& e) {
      spdlog::warn("ignoring authorized key: {}", e.what());
    }
  }
}

bool ZapAuthenticator::Authorized(const std::string& z85_key) {
  if (keys_.count(z85_key)) return true;
  Reload();
  return keys_.count(z85_key) > 0;
}

void ZapAuthenticator::Serve() {
  while (!stop_) {
    zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
    zmq::poll(&item, 1, std::chrono::milliseconds(100));
    if (!(item.revents & ZMQ_POLLIN)) continue;
    std::vector<zmq::message_t> frames;
    do {
      zmq::message_t frame;
      (void)socket_.recv(frame);
      frames.push_back(std::move(frame));
    } while (socket_.get(zmq::sockopt::rcvmore));
    // version, request id, domain, address, identity, mechanism, credentials...
    std::string status = "400", text = "malformed ZAP request", user;
    if (frames.size() >= 6 && frames[0].to_string() == "1.0") {
      const std::string mechanism = frames[5].to_string();
      if (mechanism == "CURVE" && frames.size() >= 7 && frames[6].size() == 32) {
        char z85[41];
        zmq_z85_encode(z85, static_cast<const std::uint8_t*>(frames[6].data()), 32);
        if (Authorized(z85)) {
          status = "200";
          text = "OK";
          user = z85;
        } else {
          text = "key not authorized";
          spdlog::warn("refused a connection from {}: CURVE key {} is not in {}", frames[3].to_string(), z85,
                       dir_.string());
        }
      } else {
        text = "CURVE required";
      }
    }
    const std::string request_id = frames.size() > 1 ? frames[1].to_string() : "";
    socket_.send(zmq::str_buffer("1.0"), zmq::send_flags::sndmore);
    socket_.send(zmq::buffer(request_id), zmq::send_flags::sndmore);
    socket_.send(zmq::buffer(status), zmq::send_flags::sndmore);
    socket_.send(zmq::buffer(text), zmq::send_flags::sndmore);
    socket_.send(zmq::buffer(user), zmq::send_flags::sndmore);
    socket_.send(zmq::str_buffer(""), zmq::send_flags::none);
  }
}

}  // namespace evosig::cluster
