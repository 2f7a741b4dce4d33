#include "tests/support/synthetic_run.h"

#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "master/analysis/gait_hex.h"
#include "master/analysis/recovery_metrics.h"
#include "master/analysis/signature_metrics.h"

namespace evosig::analysis {
namespace {

constexpr std::size_t kEntries = 334 * 6;

// A tripod-like gait with a per-individual phase; `flips` random entries changed.
std::string Gait(int phase, int flips, std::mt19937_64& rng) {
  std::string packed((kEntries + 7) / 8, '\0');
  for (std::size_t t = 0; t < 334; ++t)
    for (std::size_t leg = 0; leg < 6; ++leg) {
      const bool down = ((t + static_cast<std::size_t>(phase) + 11 * (leg % 2)) / 11) % 2 == 0;
      const std::size_t k = t * 6 + leg;
      if (down) packed[k >> 3] = static_cast<char>(packed[k >> 3] | (1 << (k & 7)));
    }
  std::uniform_int_distribution<std::size_t> entry(0, kEntries - 1);
  for (int i = 0; i < flips; ++i) {
    const std::size_t k = entry(rng);
    packed[k >> 3] = static_cast<char>(packed[k >> 3] ^ (1 << (k & 7)));
  }
  return packed;
}

}  // namespace

TempDir::TempDir() {
  static int counter = 0;
  path_ = std::filesystem::temp_directory_path() / fmt::format("evosig_analysis_test_{}_{}", ::getpid(), counter++);
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

void WriteText(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteSyntheticRun(const std::filesystem::path& run_dir, const SyntheticRunShape& shape) {
  std::mt19937_64 rng(20150101);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto results = run_dir / "results";
  WriteText(run_dir / "config.textproto",
            "# synthetic test run\npreset: \"smoke\"\nname: \"synthetic <test> & co\"\nreplicates: " +
                std::to_string(shape.replicates) + "\n");

  std::string evolution =
      "encoding,replicate,generation,champion_displacement,champion_angle,best_obj0,mean_obj2,evaluations,"
      "champion_cppn_neurons,champion_cppn_connections,median_cppn_neurons,median_cppn_connections\n";
  std::string champions = "encoding,replicate,displacement,angle,gait,cppn_neurons,cppn_connections\n";
  std::string signature =
      "encoding,replicate,intensity,mutant,parent_displacement,mutant_displacement,f1,f2,mutant_dead,parent_gait,"
      "mutant_gait,genome_unchanged,draws,predicted_unchanged\n";
  // Clones of the champion (an own stream, so every other number is as before they existed): fewer at
  // larger k, none for the first encoding's second replicate.
  std::mt19937_64 clones(7);
  std::string recovery = "encoding,replicate,scenario,generation,best_displacement,proportion\n";
  std::string summary = "encoding,replicate,scenario,generations_to_85,final_proportion\n";
  for (std::size_t e = 0; e < shape.encodings.size(); ++e) {
    const std::string& encoding = shape.encodings[e];
    const bool cppn = encoding != "direct";
    for (int r = 0; r < shape.replicates; ++r) {
      const double final_displacement = 1.5 + 0.3 * static_cast<double>(e) + 0.2 * unit(rng);
      for (int g = 0; g <= shape.generations; ++g) {
        const double d = final_displacement * (g + 1.0) / (shape.generations + 1.0);
        const int neurons = cppn ? 8 + g / 2 : 0, connections = cppn ? 15 + g : 0;
        evolution +=
            fmt::format("{},{},{},{:.6f},{:.3f},{:.2f},{:.3f},{},{},{},{},{}\n", encoding, r, g, d, 0.5 * unit(rng),
                        -(25 - d), 300 + 10 * unit(rng), 100 * (g + 1), neurons, connections, neurons, connections - 1);
      }
      const std::string parent_gait = Gait(r, 0, rng);
      champions +=
          fmt::format("{},{},{:.6f},0.2,{},{},{}\n", encoding, r, final_displacement, HexFromPacked(parent_gait),
                      cppn ? 8 + shape.generations / 2 : 0, cppn ? 15 + shape.generations : 0);
      for (double k : {0.25, 1.0, 4.0}) {
        for (int m = 0; m < shape.mutants; ++m) {
          // Generative encodings (larger e) change the gait more, as in the paper.
          const int flips = static_cast<int>(k * (5 + 100 * e) * unit(rng));
          const std::string mutant_gait = Gait(r + (unit(rng) < 0.1 * e ? 3 : 0), flips, rng);
          const bool dead = unit(rng) < 0.05;
          const double mutant_displacement = final_displacement * (1.2 - 2.5 * k * unit(rng) * unit(rng));
          const double predicted = 0.4 / k / (1 + static_cast<double>(e));
          const bool clone = !(e == 0 && r == 1) && unit(clones) < predicted;
          signature += clone ? fmt::format("{},{},{},{},{:.6f},{:.6f},0,0,0,{},{},1,1,{}\n", encoding, r, k, m,
                                           final_displacement, final_displacement, HexFromPacked(parent_gait),
                                           HexFromPacked(parent_gait), predicted)
                             : fmt::format("{},{},{},{},{:.6f},{:.6f},{:.17g},{:.17g},{},{},{},0,1,{}\n", encoding, r,
                                           k, m, final_displacement, mutant_displacement,
                                           PerformanceChange(final_displacement, mutant_displacement),
                                           GaitDiversity(parent_gait, mutant_gait, kEntries), dead ? 1 : 0,
                                           HexFromPacked(parent_gait), HexFromPacked(mutant_gait), predicted);
        }
      }
      for (int s = 1; s <= 3; ++s) {
        std::vector<RecoveryPoint> series;
        const double speed = 0.02 + 0.03 * unit(rng) * static_cast<double>(e + 1) / s;
        for (int g = 0; g <= shape.recovery_generations; ++g) {
          const double proportion = std::min(1.1, 0.4 + speed * g * (1 + e));
          series.push_back({g, proportion});
          recovery += fmt::format("{},{},{},{},{:.6f},{:.17g}\n", encoding, r, s, g, proportion * final_displacement,
                                  proportion);
        }
        summary +=
            fmt::format("{},{},{},{},{:.17g}\n", encoding, r, s,
                        GenerationsToThreshold(series, 0.85, shape.recovery_generations), FinalProportion(series));
      }
    }
  }
  WriteText(results / "evolution.csv", evolution);
  WriteText(results / "signature.csv", signature);
  WriteText(results / "recovery.csv", recovery);
  WriteText(results / "recovery_summary.csv", summary);
  if (shape.champions) WriteText(results / "champions.csv", champions);
}

}  // namespace evosig::analysis
