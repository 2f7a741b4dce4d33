// A small, deterministic run directory with every result CSV the orchestration writes, for the
// statistics writer and report tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evosig::analysis {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void WriteText(const std::filesystem::path& file, const std::string& text);
std::string ReadText(const std::filesystem::path& file);

struct SyntheticRunShape {
  int replicates = 4;
  int generations = 6;           // evolution rows 0..generations
  int mutants = 25;              // per replicate and intensity
  int recovery_generations = 8;  // G_d
  bool champions = true;
  std::vector<std::string> encodings = {"direct", "cpg", "cpg-fb", "ann", "supg"};  // by name, in this order
};

// Writes config.textproto and results/{evolution,signature,recovery,recovery_summary}.csv (and
// champions.csv) for `shape.encodings` (the five by default); f1 and f2 are computed from the written displacements and
// gaits with the library's own functions, as the orchestration does.
void WriteSyntheticRun(const std::filesystem::path& run_dir, const SyntheticRunShape& shape = {});

}  // namespace evosig::analysis
