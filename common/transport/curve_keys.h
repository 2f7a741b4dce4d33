// ZeroMQ CURVE key files: one Z85-encoded key (40 characters) per file; secret key files are
// written with mode 0600.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace evosig::transport {

class KeyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CurveKeyPair {
  std::string public_key;  // Z85, 40 characters
  std::string secret_key;
};

CurveKeyPair GenerateCurveKeyPair();  // throws KeyError if libzmq lacks CURVE
std::string PublicKeyOf(const std::string& secret_key);
// Reads the first 40 characters of the file; throws KeyError naming the file if it is not a key.
std::string ReadKeyFile(const std::filesystem::path& path);
// Writes PREFIX.pub and PREFIX.key.
void WriteKeyPair(const std::filesystem::path& prefix, const CurveKeyPair& pair);

}  // namespace evosig::transport
