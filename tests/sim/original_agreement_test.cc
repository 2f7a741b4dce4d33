// evosig against outcomes measured on the authors' SUPG evaluation (bench/original, exported by
// bench/original/export_reference.py into tests/data/original_supg): with the default settings,
// the same genomes give the same gait matrix and the same displacement, to well under a millimetre.
// A regression of fidelity fails here, in CI, without the authors' snapshots.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/eval/evaluate.h"
#include "common/sim/settings.h"
#include "common/util/proto_io.h"

namespace evosig::sim {
namespace {

class OriginalAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(OriginalAgreement, DefaultsReproduceTheAuthorsEvaluation) {
  const std::string base = std::string(EVOSIG_TEST_DATA) + "/original_supg/" + GetParam();
  v1::EvaluationTask task;
  *task.mutable_genome() = util::ReadJsonFile<v1::Genome>(base + ".genome.json");
  *task.mutable_settings() = DefaultSimulationSettings();
  task.set_seed(1);
  const auto original = util::ReadJsonFile<v1::EvaluationResult>(base + ".original.json");
  StartStateCache cache;
  const auto r = eval::Evaluate(task, cache);
  EXPECT_EQ(r.dead(), original.dead()) << r.death_detail();
  ASSERT_EQ(r.contact_rows(), original.contact_rows());
  EXPECT_TRUE(r.contacts() == original.contacts()) << "the gait matrices differ";
  // Measured agreement on these genomes: at most 2.1e-5 m.
  EXPECT_NEAR(r.y(), original.y(), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(SupgGenomes, OriginalAgreement,
                         ::testing::Values("champion_supg_r05", "champion_supg_r02", "champion_supg_r04", "random037",
                                           "random007", "random040"));

}  // namespace
}  // namespace evosig::sim
