#include "master/jobs/evolution_job.h"

#include <fmt/format.h>

#include <algorithm>

#include "common/genome/encoding.h"
#include "common/util/proto_io.h"
#include "master/jobs/gait_job.h"
#include "master/jobs/nsga2_state_message.h"
#include "master/jobs/part_file_sizes.h"
#include "master/jobs/recovery_job.h"
#include "master/jobs/signature_job.h"

namespace evosig::jobs {

namespace {
std::vector<const v1::EvaluationResult*> Outcomes(const HexapodNsga2& ea) {
  std::vector<const v1::EvaluationResult*> out;
  for (const auto& individual : ea.population()) out.push_back(&individual.outcome);
  return out;
}

// The lower median (an element, so a whole number) of a population's sizes.
int MedianOf(std::vector<int> values) {
  if (values.empty()) return 0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>((values.size() - 1) / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}
}  // namespace

namespace {
std::string Key(v1::Encoding encoding, std::uint32_t replicate) {
  return fmt::format("evolution/{}/{}", genome::EncodingName(encoding), config::ReplicateLabel(replicate));
}
std::filesystem::path RowsPath(const config::ExperimentContext& context, v1::Encoding encoding,
                               std::uint32_t replicate) {
  return context.parts_dir /
         fmt::format("evolution_{}_{}.csv", genome::EncodingName(encoding), config::ReplicateLabel(replicate));
}
}  // namespace

std::string ChampionRow(v1::Encoding encoding, std::uint32_t replicate, const v1::EvaluationResult& champion,
                        const v1::Genome& genome) {
  return fmt::format("{},{},{},{},{},{},{}", genome::EncodingName(encoding), replicate, champion.forward_displacement(),
                     champion.angle_degrees(), ToHex(champion.contacts()), genome.cppn().neurons_size(),
                     genome.cppn().connections_size());
}

EvolutionJob::EvolutionJob(std::shared_ptr<const config::ExperimentContext> context, v1::Encoding encoding,
                           std::uint32_t replicate, const v1::JobState* saved)
    : Nsga2Job(context, encoding, replicate,
               saved ? RestoreAlgorithm(*context, encoding, saved->evolution().algorithm())
                     : MakeAlgorithm(*context, encoding, context->SeedFor(Key(encoding, replicate))),
               {}, context->config.evolution().generations(), RowsPath(*context, encoding, replicate),
               saved ? Nsga2JobProgress{saved->evolution().told_initial(), saved->evolution().evaluations()}
                     : Nsga2JobProgress{},
               saved ? RecordedPartFileSize(*saved, RowsPath(*context, encoding, replicate)) : 0) {}

std::string EvolutionJob::key() const { return Key(encoding_, replicate_); }

void EvolutionJob::Save(v1::JobState& state) {
  state.set_encoding(encoding_);
  state.set_replicate(replicate_);
  SaveAlgorithm(*state.mutable_evolution());
  RecordPartFileSize(state, rows_);
}

void EvolutionJob::RecordGeneration() {
  const auto outcomes = Outcomes(ea_);
  const auto champion = hexapod::SelectChampion(outcomes, context_->champion);
  const auto& best = ea_.population()[champion.index].outcome;
  double best_obj0 = -1e300, obj2_sum = 0;
  int living = 0;
  for (const auto& individual : ea_.population()) {
    best_obj0 = std::max(best_obj0, individual.objectives[0]);
    if (hexapod::IsAlive(individual.outcome)) {
      obj2_sum += individual.objectives[2];
      ++living;
    }
  }
  // Genome size (the authors' fitness recorded cppn_nodes and cppn_conns): 0 for Direct, which has no CPPN.
  std::vector<int> neurons, connections;
  for (const auto& individual : ea_.population()) {
    neurons.push_back(individual.genome.cppn().neurons_size());
    connections.push_back(individual.genome.cppn().connections_size());
  }
  const auto& champion_cppn = ea_.population()[champion.index].genome.cppn();
  // mean_obj2 averages the living (the dead carry the dead value, not a diversity).
  rows_.AppendLine(fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}", genome::EncodingName(encoding_), replicate_,
                               ea_.generation(), best.forward_displacement(), best.angle_degrees(), best_obj0,
                               living ? obj2_sum / living : 0.0, progress_.evaluations, champion_cppn.neurons_size(),
                               champion_cppn.connections_size(), MedianOf(neurons), MedianOf(connections)));
}

std::vector<std::unique_ptr<Job>> EvolutionJob::FollowUps() {
  const auto outcomes = Outcomes(ea_);
  const auto champion = hexapod::SelectChampion(outcomes, context_->champion);
  const auto& individual = ea_.population()[champion.index];
  const std::string label = fmt::format("{}_{}", genome::EncodingName(encoding_), config::ReplicateLabel(replicate_));
  std::filesystem::create_directories(context_->results_dir / "champions");
  util::WriteJsonFile((context_->results_dir / "champions" / (label + ".genome.json")).string(), individual.genome);
  util::WriteJsonFile((context_->results_dir / "champions" / (label + ".result.json")).string(), individual.outcome);
  PartFile row(context_->parts_dir / fmt::format("champion_{}.csv", label));
  row.TruncateTo(0);
  row.AppendLine(ChampionRow(encoding_, replicate_, individual.outcome, individual.genome));
  row.Sync();
  rows_.Sync();

  std::vector<std::unique_ptr<Job>> next;
  const auto& config = context_->config;
  next.push_back(std::make_unique<GaitJob>(context_, encoding_, replicate_, individual.genome));
  if (config.signature().enabled())
    next.push_back(
        std::make_unique<SignatureJob>(context_, encoding_, replicate_, individual.genome, individual.outcome));
  if (config.recovery().enabled())
    for (int s = 0; s < config.recovery().scenarios_size(); ++s)
      next.push_back(std::make_unique<RecoveryJob>(context_, encoding_, replicate_, s, individual.genome,
                                                   individual.outcome.forward_displacement()));
  return next;
}

}  // namespace evosig::jobs
