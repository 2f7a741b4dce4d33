// The wire format shared by master and worker: one protobuf Envelope per ZeroMQ frame.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <zmq.hpp>

#include "proto/wire.pb.h"

namespace evosig::transport {

inline constexpr std::uint32_t kProtocolVersion = 1;
// Larger frames are refused by the socket itself (ZMQ_MAXMSGSIZE), so a peer cannot exhaust memory.
inline constexpr std::int64_t kMaxMessageBytes = 64 << 20;

// The git hash the binary was built from (both sides must match).
std::string BuildId();

zmq::message_t Pack(const v1::Envelope& envelope);
// nullopt with `error` set if the bytes are not an Envelope with a body. The protocol version is
// the caller's to check (a Hello of another version deserves a Refuse that says so).
std::optional<v1::Envelope> Unpack(const zmq::message_t& frame, std::string& error);
std::string VersionMismatch(const v1::Envelope& envelope);  // empty when it matches

v1::Envelope MakeEnvelope();  // protocol_version set, no body

}  // namespace evosig::transport
