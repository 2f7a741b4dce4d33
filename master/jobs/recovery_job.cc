#include "master/jobs/recovery_job.h"

#include <fmt/format.h>

#include <cmath>

#include "common/genome/encoding.h"
#include "common/util/proto_io.h"
#include "master/jobs/part_file_sizes.h"

namespace evosig::jobs {

namespace {

std::string Label(v1::Encoding encoding, std::uint32_t replicate, int scenario) {
  return fmt::format("{}_{}_s{}", genome::EncodingName(encoding), config::ReplicateLabel(replicate), scenario + 1);
}
std::string Key(v1::Encoding encoding, std::uint32_t replicate, int scenario) {
  return fmt::format("recovery/{}/{}/s{}", genome::EncodingName(encoding), config::ReplicateLabel(replicate),
                     scenario + 1);
}
std::filesystem::path RowsPath(const config::ExperimentContext& c, v1::Encoding encoding, std::uint32_t replicate,
                               int scenario) {
  return c.parts_dir / fmt::format("recovery_{}.csv", Label(encoding, replicate, scenario));
}
std::vector<std::uint32_t> ScenarioLegs(const config::ExperimentContext& context, int scenario) {
  const auto& legs = context.config.recovery().scenarios(scenario).removed_legs();
  return {legs.begin(), legs.end()};
}
// The initial population: mutants of the champion at the recovery intensity, from their own stream.
std::vector<v1::Genome> InitialMutants(const config::ExperimentContext& context, const std::string& key,
                                       const v1::Genome& champion) {
  random::Rng rng(context.SeedFor(key + "/initial"));
  std::vector<v1::Genome> mutants;
  for (std::uint32_t i = 0; i < context.config.evolution().population_size(); ++i) {
    v1::Genome m = champion;
    hexapod::MutateGenome(m, context.variation, context.config.recovery().intensity(), rng);
    mutants.push_back(std::move(m));
  }
  return mutants;
}

// A champion that did not walk forward leaves nothing to recover: proportion 0.
double Proportion(double best, double intact_displacement) {
  return intact_displacement > 0 ? best / intact_displacement : 0.0;
}

}  // namespace

std::string RecoveryRow(v1::Encoding encoding, std::uint32_t replicate, int scenario, std::uint64_t generation,
                        double best, double intact_displacement) {
  return fmt::format("{},{},{},{},{},{}", genome::EncodingName(encoding), replicate, scenario + 1, generation, best,
                     Proportion(best, intact_displacement));
}

RecoveryJob::RecoveryJob(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding,
                         std::uint32_t replicate, int scenario, const v1::Genome& champion, double intact_displacement)
    : Nsga2Job(context, encoding, replicate,
               MakeAlgorithm(*context, encoding, context->SeedFor(Key(encoding, replicate, scenario)),
                             InitialMutants(*context, Key(encoding, replicate, scenario), champion)),
               ScenarioLegs(*context, scenario), context->config.recovery().generations(),
               RowsPath(*context, encoding, replicate, scenario), {}, 0),
      scenario_(scenario),
      intact_displacement_(intact_displacement) {}

RecoveryJob::RecoveryJob(std::shared_ptr<const config::ExperimentContext> context, const v1::JobState& saved)
    : Nsga2Job(context, saved.encoding(), saved.replicate(),
               RestoreAlgorithm(*context, saved.encoding(), saved.recovery().algorithm()),
               ScenarioLegs(*context, static_cast<int>(saved.recovery().scenario())),
               context->config.recovery().generations(),
               RowsPath(*context, saved.encoding(), saved.replicate(), static_cast<int>(saved.recovery().scenario())),
               Nsga2JobProgress{saved.recovery().told_initial(), saved.recovery().evaluations()},
               RecordedPartFileSize(saved, RowsPath(*context, saved.encoding(), saved.replicate(),
                                                    static_cast<int>(saved.recovery().scenario())))),
      scenario_(static_cast<int>(saved.recovery().scenario())),
      intact_displacement_(saved.recovery().intact_displacement()) {
  for (int g = 0; g < saved.recovery().proportions_size(); ++g)
    proportions_.push_back({g, saved.recovery().proportions(g)});
}

std::string RecoveryJob::key() const { return Key(encoding_, replicate_, scenario_); }

void RecoveryJob::Save(v1::JobState& state) {
  state.set_encoding(encoding_);
  state.set_replicate(replicate_);
  auto* r = state.mutable_recovery();
  SaveAlgorithm(*r);
  for (const auto& point : proportions_) r->add_proportions(point.proportion);
  r->set_scenario(static_cast<std::uint32_t>(scenario_));
  r->set_intact_displacement(intact_displacement_);
  RecordPartFileSize(state, rows_);
}

void RecoveryJob::RecordGeneration() {
  // Best forward displacement among the living whose trajectory stays within the champion rule's
  // angle; 0 when none does.
  double best = 0;
  const HexapodNsga2::IndividualT* best_individual = nullptr;
  for (const auto& individual : ea_.population()) {
    const auto& r = individual.outcome;
    if (hexapod::IsAlive(r) && std::abs(r.angle_degrees()) <= context_->champion.max_angle_degrees &&
        r.forward_displacement() > best) {
      best = r.forward_displacement();
      best_individual = &individual;
    }
  }
  proportions_.push_back({static_cast<int>(ea_.generation()), Proportion(best, intact_displacement_)});
  rows_.AppendLine(RecoveryRow(encoding_, replicate_, scenario_, ea_.generation(), best, intact_displacement_));
  if (!Finished()) return;
  rows_.Sync();
  PartFile summary(context_->parts_dir /
                   fmt::format("recovery_summary_{}.csv", Label(encoding_, replicate_, scenario_)));
  summary.TruncateTo(0);
  const auto& recovery = context_->config.recovery();
  summary.AppendLine(fmt::format(
      "{},{},{},{},{}", genome::EncodingName(encoding_), replicate_, scenario_ + 1,
      analysis::GenerationsToThreshold(proportions_, recovery.threshold(), static_cast<int>(recovery.generations())),
      analysis::FinalProportion(proportions_)));
  summary.Sync();
  // The individual behind the last row, for `evosig-master replay` and the report's 3-D replays.
  if (best_individual) {
    const auto stem = context_->results_dir / "recovery" / (Label(encoding_, replicate_, scenario_) + ".best");
    std::filesystem::create_directories(stem.parent_path());
    util::WriteJsonFile(stem.string() + ".genome.json", best_individual->genome);
    util::WriteJsonFile(stem.string() + ".result.json", best_individual->outcome);
  }
}

}  // namespace evosig::jobs
