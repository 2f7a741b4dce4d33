#include "master/analysis/statistics_writer.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/util/atomic_file.h"
#include "common/util/shortest_number.h"
#include "master/analysis/descriptive.h"
#include "master/analysis/kde.h"
#include "master/analysis/rank_tests.h"
#include "master/analysis/result_schema.h"
#include "master/analysis/result_tables.h"

namespace evosig::analysis {
namespace {

namespace fs = std::filesystem;

// Relative path under results/ → content. Built completely before anything is written, so a
// malformed input leaves the previous outputs untouched.
using Outputs = std::map<fs::path, std::string>;

// Round-trip precision, locale-free: identical inputs give identical bytes.
std::string Num(double v) { return util::ShortestNumber(v); }
std::string Header(const schema::Table& table) { return schema::HeaderLine(table) + "\n"; }
std::string IntensityLabel(double k) { return fmt::format("{:g}", k); }

// One reported quantity: a sample per encoding.
struct Quantity {
  std::string name;
  bool tested = true;  // replicate-level samples: Kruskal–Wallis across encodings (pooled: no)
  std::map<EncodingKey, std::vector<double>> by_encoding;
};

std::string PairwiseTable(const Quantity& q) {
  std::string out = Header(schema::kSupplementPairwise);
  for (auto a = q.by_encoding.begin(); a != q.by_encoding.end(); ++a)
    for (auto b = std::next(a); b != q.by_encoding.end(); ++b) {
      const MannWhitneyResult r = MannWhitneyU(a->second, b->second);
      out += fmt::format("{},{},{},{},{},{},{}\n", a->first.name, b->first.name, r.n_a, r.n_b, Num(r.u), Num(r.p_value),
                         Num(r.effect_size));
    }
  return out;
}

std::string MediansTable(const std::vector<Quantity>& quantities) {
  std::string out = Header(schema::kMedians);
  for (const Quantity& q : quantities)
    for (const auto& [encoding, values] : q.by_encoding) {
      const Summary s = Summarize(values);
      out += fmt::format("{},{},{},{},{},{},{}\n", q.name, encoding.name, s.n, Num(s.median), Num(s.q1), Num(s.q3),
                         Num(s.iqr));
    }
  return out;
}

// The replicate-level samples behind the tests, for the report's box plots.
std::string SamplesTable(const std::vector<Quantity>& quantities) {
  std::string out = Header(schema::kSamples);
  for (const Quantity& q : quantities) {
    if (!q.tested) continue;
    for (const auto& [encoding, values] : q.by_encoding)
      for (double v : values) out += fmt::format("{},{},{}\n", q.name, encoding.name, Num(v));
  }
  return out;
}

std::string KruskalWallisTable(const std::vector<Quantity>& quantities) {
  std::string out = Header(schema::kKruskalWallis);
  for (const Quantity& q : quantities) {
    if (!q.tested) continue;
    std::vector<std::vector<double>> groups;
    for (const auto& entry : q.by_encoding) groups.push_back(entry.second);
    const KruskalWallisResult r = KruskalWallis(groups);
    out += fmt::format("{},{},{},{}\n", q.name, Num(r.h), r.df, Num(r.p_value));
  }
  return out;
}

// ---- evolution.csv: final performance (S1), the timeline, the scale of the run.
void AddEvolution(const EvolutionTable& t, Outputs& out, std::vector<Quantity>& quantities) {
  Quantity final_displacement{"final_displacement", true, {}};
  for (const auto& [run, last] : t.final_by_run)
    final_displacement.by_encoding[run.first].push_back(last.champion_displacement);
  out["stats/s1_final_performance.csv"] = PairwiseTable(final_displacement);
  quantities.push_back(std::move(final_displacement));

  std::string timeline = Header(schema::kPerformanceTimeline);
  for (const auto& [key, values] : t.displacement_by_generation) {
    const Summary s = Summarize(values);
    timeline +=
        fmt::format("{},{},{},{},{},{}\n", key.first.name, key.second, s.n, Num(s.median), Num(s.q1), Num(s.q3));
  }
  out["stats/performance_timeline.csv"] = timeline;

  struct Scale {
    std::size_t runs = 0;
    long long min_generation = 0, max_generation = 0;
    double evaluations = 0.0;
  };
  std::map<EncodingKey, Scale> scale;
  for (const auto& [run, last] : t.final_by_run) {
    Scale& s = scale[run.first];
    s.min_generation = s.runs == 0 ? last.generation : std::min(s.min_generation, last.generation);
    s.max_generation = std::max(s.max_generation, last.generation);
    s.evaluations += last.evaluations;
    ++s.runs;
  }
  std::string scale_csv = Header(schema::kScale);
  for (const auto& [encoding, s] : scale)
    scale_csv +=
        fmt::format("{},{},{},{},{}\n", encoding.name, s.runs, s.min_generation, s.max_generation, Num(s.evaluations));
  out["stats/scale.csv"] = scale_csv;
}

// ---- signature.csv: beneficial proportions (S2), signature location, the KDE grids.
void AddSignature(const SignatureTable& t, const StatisticsOptions& options, Outputs& out,
                  std::vector<Quantity>& quantities) {
  std::set<double> intensities;
  for (const auto& entry : t.by_replicate) intensities.insert(std::get<1>(entry.first));

  // beneficial.csv in (encoding, replicate, intensity) order.
  std::map<std::tuple<EncodingKey, long long, double>, const ReplicateSignature*> by_run;
  for (const auto& [key, s] : t.by_replicate) by_run[{std::get<0>(key), std::get<2>(key), std::get<1>(key)}] = &s;
  std::string beneficial = Header(schema::kBeneficial);
  for (const auto& [key, s] : by_run)
    beneficial +=
        fmt::format("{},{},{},{},{},{},{}\n", std::get<0>(key).name, std::get<1>(key), Num(std::get<2>(key)),
                    Num(s->counts.Proportion()), Num(s->counts.StrictProportion()), s->counts.mutants, s->counts.dead);
  out["beneficial.csv"] = beneficial;

  const GridAxis x_axis{0.0, 1.0, options.grid_points};
  const GridAxis y_axis{options.signature_f1_lo, options.signature_f1_hi, options.grid_points};
  const double steps = static_cast<double>(std::max<std::size_t>(options.grid_points, 2) - 1);
  const Eigen::Vector2d one_grid_step((x_axis.hi - x_axis.lo) / steps, (y_axis.hi - y_axis.lo) / steps);
  std::string kde_summary = Header(schema::kKdeSummary);

  for (double k : intensities) {
    const std::string label = IntensityLabel(k);
    Quantity benefit{"beneficial_k" + label, true, {}};
    Quantity strict{"beneficial_strict_k" + label, true, {}};
    Quantity replicate_f1{"replicate_median_f1_k" + label, true, {}};
    Quantity replicate_f2{"replicate_median_f2_k" + label, true, {}};
    Quantity pooled_f1{"signature_f1_k" + label, false, {}};
    Quantity pooled_f2{"signature_f2_k" + label, false, {}};
    std::map<EncodingKey, std::vector<Eigen::Vector2d>> points;
    std::map<EncodingKey, std::size_t> skipped;
    for (const auto& [key, s] : t.by_replicate) {
      if (std::get<1>(key) != k) continue;
      const EncodingKey& encoding = std::get<0>(key);
      benefit.by_encoding[encoding].push_back(s.counts.Proportion());
      strict.by_encoding[encoding].push_back(s.counts.StrictProportion());
      replicate_f1.by_encoding[encoding].push_back(Median(s.f1));
      replicate_f2.by_encoding[encoding].push_back(Median(s.f2));
      auto& f1s = pooled_f1.by_encoding[encoding];
      auto& f2s = pooled_f2.by_encoding[encoding];
      f1s.insert(f1s.end(), s.f1.begin(), s.f1.end());
      f2s.insert(f2s.end(), s.f2.begin(), s.f2.end());
      auto& p = points[encoding];
      for (std::size_t i = 0; i < s.f1.size(); ++i) {
        if (!std::isfinite(s.f1[i]) || !std::isfinite(s.f2[i])) {
          ++skipped[encoding];
          continue;
        }
        // Lethal mutants (f1 far below the range) pile up at the bottom edge, as in the paper.
        p.emplace_back(s.f2[i], std::clamp(s.f1[i], y_axis.lo, y_axis.hi));
      }
    }
    if (k == 1.0) {
      out["stats/s2_beneficial_mutations.csv"] = PairwiseTable(benefit);
      out["stats/s2_beneficial_mutations_strict.csv"] = PairwiseTable(strict);
    }
    for (const auto& [encoding, p] : points) {
      if (p.empty()) continue;
      const GaussianKde2d kde(p, one_grid_step);
      const std::vector<double> density = EvaluateOnGrid(kde, x_axis, y_axis);
      std::string grid = Header(schema::kKdeGrid);
      grid.reserve(grid.size() + density.size() * 64);
      for (std::size_t iy = 0; iy < y_axis.points; ++iy)
        for (std::size_t ix = 0; ix < x_axis.points; ++ix)
          grid +=
              fmt::format("{},{},{}\n", Num(x_axis.At(ix)), Num(y_axis.At(iy)), Num(density[iy * x_axis.points + ix]));
      out[fmt::format("kde/signature_{}_k{}.csv", encoding.name, label)] = grid;
      const Eigen::Matrix2d& c = kde.kernel_covariance();
      kde_summary += fmt::format("{},{},{},{},{},{},{},{}\n", encoding.name, Num(k), p.size(), skipped[encoding],
                                 kde.regularised() ? 1 : 0, Num(c(0, 0)), Num(c(0, 1)), Num(c(1, 1)));
      if (kde.regularised())
        spdlog::warn(
            "statistics: signature of {} at k={} is degenerate ({} points); kernel "
            "widened by one grid step",
            encoding.name, label, p.size());
    }
    for (Quantity* q : {&benefit, &strict, &pooled_f1, &pooled_f2, &replicate_f1, &replicate_f2})
      quantities.push_back(std::move(*q));
  }
  if (!intensities.contains(1.0))
    spdlog::warn("statistics: no mutants at intensity 1 in signature.csv; S2 tables skipped");
  out["kde/summary.csv"] = kde_summary;
}

// ---- signature.csv: unchanged mutants (docs/analysis.md), per champion and intensity, and the signature
// medians pooled per encoding and intensity over all mutants and over the changed ones (genome differs).
void AddUnchangedMutants(const SignatureTable& t, Outputs& out) {
  std::map<std::tuple<EncodingKey, long long, double>, const ReplicateSignature*> by_run;
  for (const auto& [key, s] : t.by_replicate) by_run[{std::get<0>(key), std::get<2>(key), std::get<1>(key)}] = &s;
  std::string unchanged = Header(schema::kUnchangedMutants);
  for (const auto& [key, s] : by_run)
    unchanged +=
        fmt::format("{},{},{},{},{},{},{},{}\n", std::get<0>(key).name, std::get<1>(key), Num(std::get<2>(key)),
                    s->f1.size(), std::count(s->genome_unchanged.begin(), s->genome_unchanged.end(), true),
                    s->behaviour_unchanged, Num(s->predicted_unchanged), s->draws);
  out["stats/unchanged_mutants.csv"] = unchanged;

  struct Pooled {
    std::vector<double> f1, f2, changed_f1, changed_f2;
  };
  std::map<std::pair<EncodingKey, double>, Pooled> pooled;
  for (const auto& [key, s] : t.by_replicate) {
    Pooled& p = pooled[{std::get<0>(key), std::get<1>(key)}];
    for (std::size_t i = 0; i < s.f1.size(); ++i) {
      p.f1.push_back(s.f1[i]);
      p.f2.push_back(s.f2[i]);
      if (s.genome_unchanged[i]) continue;
      p.changed_f1.push_back(s.f1[i]);
      p.changed_f2.push_back(s.f2[i]);
    }
  }
  std::string medians = Header(schema::kSignatureMedians);
  const auto row = [&](const EncodingKey& encoding, double k, const char* subset, const std::vector<double>& f1,
                       const std::vector<double>& f2) {
    if (f1.empty()) {
      medians += fmt::format("{},{},{},0,,,,,,\n", encoding.name, Num(k), subset);
      return;
    }
    const Summary a = Summarize(f1), b = Summarize(f2);
    medians += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", encoding.name, Num(k), subset, a.n, Num(a.median),
                           Num(a.q1), Num(a.q3), Num(b.median), Num(b.q1), Num(b.q3));
  };
  for (const auto& [key, p] : pooled) {
    row(key.first, key.second, "all", p.f1, p.f2);
    row(key.first, key.second, "changed", p.changed_f1, p.changed_f2);
  }
  out["stats/signature_medians.csv"] = medians;
}

// ---- recovery.csv: the recovery timeline.
void AddRecoveryTimeline(const RecoveryTable& t, Outputs& out) {
  std::string timeline = Header(schema::kRecoveryTimeline);
  for (const auto& [key, values] : t.proportion_by_generation) {
    const Summary s = Summarize(values);
    timeline += fmt::format("{},{},{},{},{},{},{}\n", std::get<0>(key).name, std::get<1>(key), std::get<2>(key), s.n,
                            Num(s.median), Num(s.q1), Num(s.q3));
  }
  out["stats/recovery_timeline.csv"] = timeline;
}

// ---- recovery_summary.csv: generations to 85 % (S3–S5) and the recovered proportion.
void AddRecoverySummary(const RecoverySummaryTable& t, Outputs& out, std::vector<Quantity>& quantities) {
  std::map<long long, std::pair<Quantity, Quantity>> by_scenario;
  for (const auto& [key, outcome] : t.by_run) {
    const long long scenario = std::get<1>(key);
    auto [it, fresh] = by_scenario.try_emplace(scenario);
    if (fresh) {
      it->second.first.name = fmt::format("generations_to_85_scenario{}", scenario);
      it->second.second.name = fmt::format("final_proportion_scenario{}", scenario);
    }
    it->second.first.by_encoding[std::get<0>(key)].push_back(outcome.generations_to_threshold);
    it->second.second.by_encoding[std::get<0>(key)].push_back(outcome.final_proportion);
  }
  for (auto& [scenario, pair] : by_scenario) {
    // The paper's supplement numbers the scenario tables S3, S4, S5.
    const std::string file = scenario >= 1 && scenario <= 3
                                 ? fmt::format("stats/s{}_recovery_scenario{}.csv", scenario + 2, scenario)
                                 : fmt::format("stats/recovery_scenario{}.csv", scenario);
    out[file] = PairwiseTable(pair.first);
    out[fmt::format("stats/recovery_final_proportion_scenario{}.csv", scenario)] = PairwiseTable(pair.second);
    quantities.push_back(std::move(pair.first));
    quantities.push_back(std::move(pair.second));
  }
}

// ---- gait_frequency.csv: the champions' gait frequency (protocol §7), one value per replicate.
void AddGaitFrequency(const GaitFrequencyTable& t, std::vector<Quantity>& quantities) {
  Quantity count_mean, count_max, dft_mean;
  count_mean.name = "gait_frequency_hz";
  count_max.name = "gait_frequency_max_hz";
  dft_mean.name = "gait_frequency_dft_hz";
  for (const auto& [key, f] : t.by_run) {
    count_mean.by_encoding[key.first].push_back(f.count_mean);
    count_max.by_encoding[key.first].push_back(f.count_max);
    dft_mean.by_encoding[key.first].push_back(f.dft_mean);
  }
  quantities.push_back(std::move(count_mean));
  quantities.push_back(std::move(count_max));
  quantities.push_back(std::move(dft_mean));
}

// Removes CSVs an earlier call wrote that are not part of `out` (their input is gone now).
void RemoveStaleOutputs(const fs::path& results, const Outputs& out) {
  std::vector<fs::path> candidates = {results / "beneficial.csv"};
  for (const char* dir : {"stats", "kde"}) {
    std::error_code error;
    if (!fs::is_directory(results / dir, error)) continue;
    for (const auto& entry : fs::directory_iterator(results / dir))
      if (entry.path().extension() == ".csv") candidates.push_back(entry.path());
  }
  for (const fs::path& file : candidates) {
    if (out.contains(fs::relative(file, results))) continue;
    std::error_code error;
    if (fs::remove(file, error)) spdlog::info("statistics: removed stale {}", file.string());
  }
}

template <typename Table, typename Reader>
bool ReadIfPresent(const fs::path& csv, Reader read, Table& table) {
  if (!fs::exists(csv)) {
    spdlog::info("statistics: {} absent, skipping its part", csv.string());
    return false;
  }
  table = read(csv);
  return true;
}

}  // namespace

void WriteStatistics(const fs::path& run_dir, const StatisticsOptions& options) {
  const fs::path results = run_dir / "results";
  Outputs out;
  std::vector<Quantity> quantities;

  EvolutionTable evolution;
  if (ReadIfPresent(results / "evolution.csv", ReadEvolution, evolution)) AddEvolution(evolution, out, quantities);
  SignatureTable signature;
  if (ReadIfPresent(results / "signature.csv", ReadSignature, signature)) {
    AddSignature(signature, options, out, quantities);
    AddUnchangedMutants(signature, out);
  }
  RecoveryTable recovery;
  if (ReadIfPresent(results / "recovery.csv", ReadRecovery, recovery)) AddRecoveryTimeline(recovery, out);
  RecoverySummaryTable summary;
  if (ReadIfPresent(results / "recovery_summary.csv", ReadRecoverySummary, summary))
    AddRecoverySummary(summary, out, quantities);
  GaitFrequencyTable gait;
  if (ReadIfPresent(results / "gait_frequency.csv", ReadGaitFrequency, gait)) AddGaitFrequency(gait, quantities);

  if (!quantities.empty()) {
    out["stats/medians.csv"] = MediansTable(quantities);
    out["stats/kruskal_wallis.csv"] = KruskalWallisTable(quantities);
    out["stats/samples.csv"] = SamplesTable(quantities);
  }
  for (const auto& [relative, content] : out) util::WriteFileAtomically(results / relative, content);
  RemoveStaleOutputs(results, out);
  // The one declaration of every table, beside them, for the report script and any other reader.
  std::error_code error;
  if (fs::is_directory(results, error)) util::WriteFileAtomically(results / "schema.json", schema::SchemaJson());
  spdlog::info("statistics: wrote {} files under {}", out.size(), results.string());
}

void WriteStatistics(const fs::path& run_dir) { WriteStatistics(run_dir, StatisticsOptions{}); }

}  // namespace evosig::analysis
