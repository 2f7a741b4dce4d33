#include "master/report/report_script.h"

#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <vector>

#include "master/analysis/statistics_writer.h"

extern char** environ;

namespace evosig::report {
namespace {

long MaxRssKib(int who) {
  rusage usage{};
  getrusage(who, &usage);
  return usage.ru_maxrss;
}

// Runs argv[0] (searched on PATH) and waits. Returns the exit status, -1 if it could not be started
// (errno in *spawn_error), or 128 + signal if it was killed.
int RunProcess(const std::vector<std::string>& args, int* spawn_error) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (error != 0) {
    *spawn_error = error;
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

std::filesystem::path ReportScriptPath() {
  if (const char* overridden = std::getenv("EVOSIG_REPORT_SCRIPT"); overridden && *overridden) return overridden;
  // An installed master (PREFIX/bin) finds the script in PREFIX/share/evosig; a master in the build
  // tree uses the source tree's.
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto installed = self.parent_path() / ".." / EVOSIG_REPORT_SCRIPT_INSTALLED;
    if (std::filesystem::exists(installed, error)) return std::filesystem::weakly_canonical(installed, error);
  }
  return EVOSIG_REPORT_SCRIPT_DEFAULT;
}

int RunReport(const std::filesystem::path& run_dir, const std::string& python,
              const std::vector<std::string>& script_args) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    analysis::WriteStatistics(run_dir);
  } catch (const std::exception& e) {
    spdlog::error("report: statistics failed: {}", e.what());
    return 1;
  }
  const std::filesystem::path script = ReportScriptPath();
  if (!std::filesystem::exists(script)) {
    spdlog::error("report: script {} not found (set EVOSIG_REPORT_SCRIPT)", script.string());
    return 1;
  }
  // Time and peak memory of each half, for the paper-width rehearsal (docs/deployment.md).
  const auto t1 = std::chrono::steady_clock::now();
  spdlog::info("report: statistics in {:.2f} s (this process's peak RSS {} MiB so far)",
               std::chrono::duration<double>(t1 - t0).count(), MaxRssKib(RUSAGE_SELF) / 1024);
  spdlog::info("report: {} {}", python, script.string());
  int spawn_error = 0;
  std::filesystem::path page = run_dir / "report" / "index.html";
  for (std::size_t i = 0; i + 1 < script_args.size(); ++i)
    if (script_args[i] == "--out") page = std::filesystem::path(script_args[i + 1]) / "index.html";
  std::vector<std::string> command = {python, script.string(), run_dir.string()};
  command.insert(command.end(), script_args.begin(), script_args.end());
  const int status = RunProcess(command, &spawn_error);
  if (status == -1) {
    spdlog::error("report: cannot run the Python interpreter '{}': {}", python,
                  spawn_error ? std::strerror(spawn_error) : "wait failed");
    return 1;
  }
  if (status == kReportWithoutFigures) {
    spdlog::warn(
        "report: {} cannot import matplotlib: {} has every table but no figures "
        "(install python3-matplotlib or pass another --python)",
        python, page.string());
    return 0;
  }
  if (status != 0) {
    spdlog::error("report: {} {} exited with status {}", python, script.string(), status);
    return 1;
  }
  spdlog::info("report: wrote {} in {:.2f} s (largest child's peak RSS {} MiB)", page.string(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(),
               MaxRssKib(RUSAGE_CHILDREN) / 1024);
  return 0;
}

}  // namespace evosig::report
