// The embedded default: worker processes started by the master on this machine, on loopback.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace evosig::run {

class LocalWorkers {
 public:
  LocalWorkers() = default;
  ~LocalWorkers();
  LocalWorkers(const LocalWorkers&) = delete;
  LocalWorkers& operator=(const LocalWorkers&) = delete;

  // Starts `count` copies of `binary --connect endpoint [extra...]`, each logging to
  // log_dir/worker-<i>.log.
  void Start(const std::string& binary, const std::string& endpoint, int count, const std::filesystem::path& log_dir,
             const std::vector<std::string>& extra = {});
  // Asks them to stop (SIGTERM), waits up to `grace_seconds`, then kills what is left.
  void Stop(double grace_seconds = 3.0);
  const std::vector<pid_t>& pids() const { return pids_; }

 private:
  std::vector<pid_t> pids_;
};

// The worker binary next to this executable (installed) or in the build tree's worker/.
std::string DefaultWorkerBinary();

}  // namespace evosig::run
