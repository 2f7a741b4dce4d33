#include "master/run/results_merge.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/genome/encoding.h"
#include "common/util/atomic_file.h"
#include "common/util/proto_io.h"
#include "master/analysis/result_schema.h"
#include "master/jobs/evolution_job.h"
#include "master/jobs/gait_job.h"
#include "master/jobs/recovery_job.h"
#include "master/jobs/signature_job.h"

namespace evosig {

namespace {

void Merge(const ExperimentContext& c, const schema::Table& table, const std::vector<std::string>& part_names) {
  std::string out = schema::HeaderLine(table) + "\n";
  bool any = false;
  for (const auto& name : part_names) {
    const auto path = c.parts_dir / name;
    if (!std::filesystem::exists(path)) continue;
    // Complete lines only: a running job may be in the middle of appending one (a partial report).
    const std::string rows = ReadWholeFile(path.string());
    out += rows.substr(0, rows.rfind('\n') + 1);
    any = true;
  }
  if (any) WriteFileAtomically(c.results_dir / table.file, out);
}

}  // namespace

void MergeResults(const ExperimentContext& c) {
  std::vector<std::string> evolution, champions, gait, signature, recovery, summary;
  for (int e : c.config.encodings()) {
    const auto name = EncodingName(static_cast<v1::Encoding>(e));
    for (std::uint32_t r = 0; r < c.config.replicates(); ++r) {
      const std::string label = fmt::format("{}_{}", name, ReplicateLabel(r));
      evolution.push_back(fmt::format("evolution_{}.csv", label));
      champions.push_back(fmt::format("champion_{}.csv", label));
      gait.push_back(fmt::format("gait_{}.csv", label));
      signature.push_back(fmt::format("signature_{}.csv", label));
      for (int s = 0; s < c.config.recovery().scenarios_size(); ++s) {
        recovery.push_back(fmt::format("recovery_{}_s{}.csv", label, s + 1));
        summary.push_back(fmt::format("recovery_summary_{}_s{}.csv", label, s + 1));
      }
    }
  }
  Merge(c, schema::kEvolution, evolution);
  Merge(c, schema::kChampions, champions);
  Merge(c, schema::kGaitFrequencies, gait);
  Merge(c, schema::kSignature, signature);
  Merge(c, schema::kRecovery, recovery);
  Merge(c, schema::kRecoverySummary, summary);
}

}  // namespace evosig
