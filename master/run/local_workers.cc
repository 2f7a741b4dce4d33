#include "master/run/local_workers.h"

#include <fcntl.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace evosig::run {

LocalWorkers::~LocalWorkers() { Stop(0.5); }

void LocalWorkers::Start(const std::string& binary, const std::string& endpoint, int count,
                         const std::filesystem::path& log_dir, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {binary, "--connect", endpoint, "--max-silence", "60"};
  args.insert(args.end(), extra.begin(), extra.end());
  if (count <= 0) return;
  if (access(binary.c_str(), X_OK) != 0)
    throw std::runtime_error("worker binary " + binary + " is not executable (use --worker-bin)");
  std::filesystem::create_directories(log_dir);
  for (int i = 0; i < count; ++i) {
    const std::string log = (log_dir / ("worker-" + std::to_string(i) + ".log")).string();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed while starting local workers");
    if (pid == 0) {
      // Local workers die with their master, even when it is killed with SIGKILL.
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        ::close(fd);
      }
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(binary.c_str(), argv.data());
      _exit(127);
    }
    pids_.push_back(pid);
  }
  spdlog::info("started {} local worker(s) ({}) on {}", count, binary, endpoint);
}

void LocalWorkers::Stop(double grace_seconds) {
  for (pid_t pid : pids_) kill(pid, SIGTERM);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_seconds);
  for (pid_t pid : pids_) {
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() >= until) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  pids_.clear();
}

std::string DefaultWorkerBinary() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const auto& candidate :
         {self.parent_path() / "evosig-worker", self.parent_path() / ".." / "worker" / "evosig-worker"})
      if (std::filesystem::exists(candidate)) return std::filesystem::weakly_canonical(candidate).string();
  }
  return "evosig-worker";
}

}  // namespace evosig::run
