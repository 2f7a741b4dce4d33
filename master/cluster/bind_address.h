// Which endpoints are safe without authentication, and what to tell workers to connect to.
#pragma once

#include <string>

namespace evosig::cluster {

// tcp://127.x.y.z:..., tcp://localhost:..., tcp://[::1]:..., ipc:// and inproc:// stay on this machine.
bool IsLoopbackEndpoint(const std::string& endpoint);

// The endpoint as workers should dial it: a wildcard bind (0.0.0.0) becomes this host's first
// non-loopback IPv4 address (node names may not resolve on a cluster), or 127.0.0.1 without one.
std::string AdvertisedEndpoint(const std::string& bound_endpoint);

}  // namespace evosig::cluster
