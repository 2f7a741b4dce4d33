// The surrogate evaluation (rehearsals only): deterministic per individual, of the real shape, and
// never answering with the physics' settings hash.
#include "common/eval/surrogate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/genome/validate.h"
#include "common/util/contact_bits.h"
#include "tests/support/sim_fixtures.h"

namespace evosig::sim {
namespace {

using testing::TaskFor;
using testing::TripodGenome;

std::string Bytes(v1::EvaluationResult r) {
  r.clear_task_id();
  r.clear_seed();
  return r.SerializeAsString();
}

class CountingSink : public eval::TraceSink {
 public:
  void OnControlStep(const eval::TraceSample& s) override {
    ++rows;
    last = s;
  }
  int rows = 0;
  eval::TraceSample last{};
};

TEST(Surrogate, TheSameIndividualAlwaysGetsTheSameOutcomeWhateverTheSeedOrTaskId) {
  auto task = TaskFor(TripodGenome());
  const auto first = eval::SurrogateEvaluate(task);
  task.set_seed(987654321);
  task.set_task_id(99);
  const auto second = eval::SurrogateEvaluate(task);
  EXPECT_EQ(Bytes(first), Bytes(second));
  EXPECT_EQ(second.seed(), 987654321u);  // the task's seed is still recorded, as physics does
  EXPECT_EQ(second.task_id(), 99u);
}

TEST(Surrogate, AnotherGenomeOrOtherRemovedLegsGiveAnotherOutcome) {
  const auto intact = eval::SurrogateEvaluate(TaskFor(TripodGenome()));
  const auto damaged = eval::SurrogateEvaluate(TaskFor(TripodGenome(), {1}));
  auto other_genome = TripodGenome();
  other_genome.set_direct_genes(0, other_genome.direct_genes(0) == 0.5 ? 0.25 : 0.5);
  const auto other = eval::SurrogateEvaluate(TaskFor(other_genome));
  EXPECT_NE(intact.forward_displacement(), damaged.forward_displacement());
  EXPECT_NE(intact.forward_displacement(), other.forward_displacement());
  // The order the removed legs are listed in names the same robot.
  EXPECT_EQ(Bytes(eval::SurrogateEvaluate(TaskFor(TripodGenome(), {1, 4}))),
            Bytes(eval::SurrogateEvaluate(TaskFor(TripodGenome(), {4, 1}))));
}

TEST(Surrogate, OutcomesHaveTheRealShapeVariedValuesAndRareDeaths) {
  random::Rng rng(2026);
  const int n = 2000;
  int dead = 0;
  std::set<double> displacements;
  double min_y = 1e9, max_y = -1e9;
  for (int i = 0; i < n; ++i) {
    const auto encoding = static_cast<v1::Encoding>(1 + i % 5);
    const auto task = TaskFor(genome::RandomGenome(encoding, rng),
                              i % 3 == 0 ? std::vector<std::uint32_t>{2} : std::vector<std::uint32_t>{});
    const auto r = eval::SurrogateEvaluate(task);
    ASSERT_EQ(r.contact_rows(), static_cast<std::uint32_t>(ControlSteps(task.settings())));
    ASSERT_EQ(r.contact_rows(), 334u);
    ASSERT_EQ(r.contact_legs(), 6u);
    ASSERT_EQ(r.contacts().size(), util::PackedBytes(334 * 6));
    ASSERT_TRUE(std::isfinite(r.x()) && std::isfinite(r.y()));
    EXPECT_EQ(r.forward_displacement(), r.y());
    EXPECT_NEAR(r.angle_degrees(), std::atan2(-r.x(), r.y()) * 180.0 / 3.141592653589793, 1e-9);
    if (!task.removed_legs().empty()) {  // a removed leg never touches the ground
      for (std::uint32_t k = 0; k < r.contact_rows(); ++k) ASSERT_FALSE(util::GetBit(r.contacts(), k * 6 + 2));
    }
    dead += r.dead();
    if (r.dead()) {
      EXPECT_EQ(r.death_reason(), v1::DEATH_REASON_TORSO_CONTACT);
      EXPECT_NE(r.death_detail().find("surrogate"), std::string::npos);
    }
    displacements.insert(r.forward_displacement());
    min_y = std::min(min_y, r.y());
    max_y = std::max(max_y, r.y());
  }
  EXPECT_GT(dead, 0);
  EXPECT_LT(dead, n / 20);  // rare
  EXPECT_GT(displacements.size(), static_cast<std::size_t>(n * 9 / 10));
  EXPECT_LT(min_y, 0.0);
  EXPECT_GT(max_y, 1.0);
}

TEST(Surrogate, RecordsJointTargetsAndATraceOfTheRealLengths) {
  auto task = TaskFor(TripodGenome());
  task.set_record_joint_targets(true);
  CountingSink sink;
  const auto r = eval::SurrogateEvaluate(task, &sink);
  const int warmup = task.settings().controller_warmup_call() ? 1 : 0;
  EXPECT_EQ(r.joint_targets_size(), 18 * (static_cast<int>(r.contact_rows_recorded()) + warmup));
  EXPECT_EQ(sink.rows, static_cast<int>(r.contact_rows_recorded()));
  EXPECT_NEAR(sink.last.torso_position[0], r.x(), 1e-12);
  EXPECT_NEAR(sink.last.torso_position[1], r.y(), 1e-12);
  task.set_record_joint_targets(false);
  EXPECT_EQ(Bytes(eval::SurrogateEvaluate(task)).size() < Bytes(r).size(), true);
  EXPECT_EQ(eval::SurrogateEvaluate(task).forward_displacement(), r.forward_displacement());
}

TEST(Surrogate, RejectsBadInputAsPhysicsDoes) {
  auto task = TaskFor(TripodGenome(), {7});
  EXPECT_THROW(eval::SurrogateEvaluate(task), eval::InvalidTask);
  auto bad_genome = TaskFor(TripodGenome());
  bad_genome.mutable_genome()->clear_direct_genes();
  EXPECT_THROW(eval::SurrogateEvaluate(bad_genome), genome::InvalidGenome);
}

TEST(Surrogate, ItsSettingsHashDiffersFromThePhysicsOne) {
  EXPECT_EQ(eval::EvaluatorSettingsHash(false), SimulationSettingsHash(DefaultSimulationSettings()));
  EXPECT_NE(eval::EvaluatorSettingsHash(true), eval::EvaluatorSettingsHash(false));
  EXPECT_NE(eval::EvaluatorSettingsHash(true), 0u);
}

}  // namespace
}  // namespace evosig::sim
