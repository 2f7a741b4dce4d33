#include "master/jobs/results_merge.h"

#include <fmt/format.h>

#include <fstream>
#include <optional>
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

namespace evosig::jobs {

namespace {

// Copies the complete lines of `path` (a running job may be in the middle of appending one, for a
// partial report) into `out` in pieces: at paper scale a table is hundreds of megabytes, and
// holding it (and its parts) in memory was the master's peak at the end of the rehearsal.
void AppendCompleteLines(const std::filesystem::path& path, util::AtomicFileWriter& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::vector<char> buffer(1 << 20);
  std::string carry;  // bytes after the last newline seen so far
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::string_view chunk(buffer.data(), static_cast<std::size_t>(in.gcount()));
    const auto last = chunk.rfind('\n');
    if (last == std::string_view::npos) {
      carry.append(chunk);
      continue;
    }
    out.Append(carry);
    out.Append(chunk.substr(0, last + 1));
    carry.assign(chunk.substr(last + 1));
  }
}

void Merge(const config::ExperimentContext& c, const analysis::schema::Table& table,
           const std::vector<std::string>& part_names) {
  std::optional<util::AtomicFileWriter> out;
  for (const auto& name : part_names) {
    const auto path = c.parts_dir / name;
    if (!std::filesystem::exists(path)) continue;
    if (!out) {
      out.emplace(c.results_dir / table.file);
      out->Append(analysis::schema::HeaderLine(table) + "\n");
    }
    AppendCompleteLines(path, *out);
  }
  if (out) out->Commit();
}

}  // namespace

void MergeResults(const config::ExperimentContext& c) {
  std::vector<std::string> evolution, champions, gait, signature, recovery, summary;
  for (int e : c.config.encodings()) {
    const auto name = genome::EncodingName(static_cast<v1::Encoding>(e));
    for (std::uint32_t r = 0; r < c.config.replicates(); ++r) {
      const std::string label = fmt::format("{}_{}", name, config::ReplicateLabel(r));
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
  Merge(c, analysis::schema::kEvolution, evolution);
  Merge(c, analysis::schema::kChampions, champions);
  Merge(c, analysis::schema::kGaitFrequencies, gait);
  Merge(c, analysis::schema::kSignature, signature);
  Merge(c, analysis::schema::kRecovery, recovery);
  Merge(c, analysis::schema::kRecoverySummary, summary);
}

}  // namespace evosig::jobs
