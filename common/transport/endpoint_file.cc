#include "common/transport/endpoint_file.h"

#include <fstream>

namespace evosig::transport {

std::string ReadEndpointFile(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace evosig::transport
