// The master's rendezvous file (RUN_DIR/master.endpoint): one line, the endpoint workers connect to.
// The master writes it atomically (master/run/runner.cc), so a reader never sees a partial line.
#pragma once

#include <string>

namespace evosig::transport {

// The file's first line, or "" while the file is missing or empty.
std::string ReadEndpointFile(const std::string& path);

}  // namespace evosig::transport
