// Runs of the smoke experiment through the real binaries, shared by the cluster and checkpoint tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/process.h"

namespace evosig::testing {

inline const std::string kMaster = EVOSIG_MASTER_BIN;
inline const std::string kWorker = EVOSIG_WORKER_BIN;

inline std::filesystem::path RunDirFor(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / ("evosig_" + name + "_" + std::to_string(getpid()));
}

inline std::filesystem::path FreshRunDir(const std::string& name) {
  const auto dir = RunDirFor(name);
  std::filesystem::remove_all(dir);
  return dir;
}

inline std::vector<std::string> MasterRun(const std::filesystem::path& dir, int local_workers,
                                          const std::string& preset = "smoke") {
  return {kMaster,      "run",        "--preset",        preset,
          "--out",      dir.string(), "--local-workers", std::to_string(local_workers),
          "--no-report"};
}

// The endpoint a running master wrote to its rendezvous file.
inline std::string EndpointOf(const std::filesystem::path& dir) {
  const std::string text = ReadFile(dir / "master.endpoint");
  return text.substr(0, text.find('\n'));
}

inline std::vector<std::string> WorkerFor(const std::filesystem::path& dir) {
  return {kWorker, "--connect", EndpointOf(dir), "--max-silence", "30"};
}

// The smoke experiment with local workers, run to completion; returns its results tree.
// `config_text`, when given, is a config (protobuf text) run instead of the plain smoke preset.
inline std::vector<std::pair<std::string, std::string>> RunSmoke(const std::string& name, int workers,
                                                                 const std::string& config_text = "") {
  const auto dir = FreshRunDir(name);
  std::filesystem::create_directories(dir);
  std::vector<std::string> command = MasterRun(dir, workers);
  if (!config_text.empty()) {
    const auto config = dir.parent_path() / (dir.filename().string() + ".textproto");
    std::ofstream(config) << config_text;
    command[2] = "--config";
    command[3] = config.string();
  }
  Process master(command, (dir.parent_path() / (dir.filename().string() + ".log")).string());
  EXPECT_EQ(master.Wait(std::chrono::seconds(240)), 0)
      << "master log: " << (dir.parent_path() / (dir.filename().string() + ".log"));
  return TreeContents(dir / "results");
}

}  // namespace evosig::testing
