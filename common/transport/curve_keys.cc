#include "common/transport/curve_keys.h"

#include <sys/stat.h>
#include <zmq.h>

#include <fstream>

namespace evosig::transport {

CurveKeyPair GenerateCurveKeyPair() {
  char public_key[41], secret_key[41];
  if (zmq_curve_keypair(public_key, secret_key) != 0)
    throw KeyError("this libzmq cannot make CURVE keys (built without libsodium?)");
  return {public_key, secret_key};
}

std::string PublicKeyOf(const std::string& secret_key) {
  char public_key[41];
  if (secret_key.size() != 40 || zmq_curve_public(public_key, secret_key.c_str()) != 0)
    throw KeyError("not a Z85 CURVE secret key");
  return public_key;
}

std::string ReadKeyFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw KeyError("cannot read key file " + path.string());
  std::string key;
  in >> key;
  if (key.size() != 40) throw KeyError(path.string() + " does not hold a 40-character Z85 CURVE key");
  unsigned char raw[32];
  if (!zmq_z85_decode(raw, key.c_str())) throw KeyError(path.string() + " does not hold a valid Z85 key");
  return key;
}

void WriteKeyPair(const std::filesystem::path& prefix, const CurveKeyPair& pair) {
  if (prefix.has_parent_path()) std::filesystem::create_directories(prefix.parent_path());
  const std::string secret_path = prefix.string() + ".key";
  {
    std::ofstream secret(secret_path, std::ios::trunc);
    if (!secret) throw KeyError("cannot write " + secret_path);
    secret << pair.secret_key << '\n';
  }
  ::chmod(secret_path.c_str(), 0600);
  std::ofstream pub(prefix.string() + ".pub", std::ios::trunc);
  if (!pub) throw KeyError("cannot write " + prefix.string() + ".pub");
  pub << pair.public_key << '\n';
}

}  // namespace evosig::transport
