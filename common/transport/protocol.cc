#include "common/transport/protocol.h"

namespace evosig::transport {

std::string BuildId() { return EVOSIG_BUILD_ID; }

v1::Envelope MakeEnvelope() {
  v1::Envelope e;
  e.set_protocol_version(kProtocolVersion);
  return e;
}

zmq::message_t Pack(const v1::Envelope& envelope) {
  zmq::message_t frame(envelope.ByteSizeLong());
  envelope.SerializeToArray(frame.data(), static_cast<int>(frame.size()));
  return frame;
}

std::optional<v1::Envelope> Unpack(const zmq::message_t& frame, std::string& error) {
  v1::Envelope e;
  if (!e.ParseFromArray(frame.data(), static_cast<int>(frame.size()))) {
    error = "not a protobuf Envelope (" + std::to_string(frame.size()) + " bytes)";
    return std::nullopt;
  }
  if (e.body_case() == v1::Envelope::BODY_NOT_SET) {
    error = "an Envelope without a body";
    return std::nullopt;
  }
  return e;
}

std::string VersionMismatch(const v1::Envelope& e) {
  if (e.protocol_version() == kProtocolVersion) return {};
  return "protocol version " + std::to_string(e.protocol_version()) + " is not this master's version " +
         std::to_string(kProtocolVersion);
}

}  // namespace evosig::transport
