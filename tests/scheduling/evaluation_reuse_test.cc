// The identity of an evaluation and the reuse plan of a batch (master/scheduling/evaluation_reuse.h).
#include "master/scheduling/evaluation_reuse.h"

#include <gtest/gtest.h>

#include "common/sim/settings.h"

namespace evosig::scheduling {
namespace {

v1::Genome Direct(std::initializer_list<double> genes) {
  v1::Genome g;
  for (double x : genes) g.add_direct_genes(x);
  return g;
}

TEST(EvaluationIdentity, EqualTasksHaveEqualBytesWhateverTheLegOrder) {
  const std::vector<std::uint32_t> a{1, 4}, b{4, 1};
  EXPECT_EQ(EvaluationIdentity(Direct({0.5, 0.25}), a, false), EvaluationIdentity(Direct({0.5, 0.25}), b, false));
}

TEST(EvaluationIdentity, AnythingTheResultDependsOnChangesTheBytes) {
  const std::vector<std::uint32_t> none, one{1};
  const std::string base = EvaluationIdentity(Direct({0.5, 0.25}), none, false);
  EXPECT_NE(base, EvaluationIdentity(Direct({0.5, 0.250000001}), none, false));
  EXPECT_NE(base, EvaluationIdentity(Direct({0.25, 0.5}), none, false));
  EXPECT_NE(base, EvaluationIdentity(Direct({0.5, 0.25}), one, false));
  EXPECT_NE(base, EvaluationIdentity(Direct({0.5, 0.25}), none, true));
  v1::Genome other_encoding = Direct({0.5, 0.25});
  other_encoding.set_encoding(v1::ENCODING_CPG);
  EXPECT_NE(base, EvaluationIdentity(other_encoding, none, false));
}

TEST(EvaluationIdentity, OnlyTheExactStepperAllowsReuse) {
  v1::SimulationSettings s = sim::DefaultSimulationSettings();
  EXPECT_TRUE(ReuseIsExact(s));
  s.set_stepper(v1::STEPPER_QUICK_STEP);
  EXPECT_FALSE(ReuseIsExact(s));
}

TEST(IdentityIndex, AHashCollisionIsCountedAndNeverAHit) {
  IdentityIndex index([](std::string_view) { return std::uint64_t{0}; });  // every identity collides
  index.Insert("first", 1);
  index.Insert("second", 2);
  index.Insert("first", 3);  // the first value for an identity stays
  EXPECT_EQ(index.Find("first"), 1u);
  EXPECT_EQ(index.Find("second"), 2u);
  EXPECT_EQ(index.collisions(), 0u);
  EXPECT_EQ(index.Find("third"), std::nullopt);
  EXPECT_EQ(index.collisions(), 1u);
}

jobs::TaskSpec Spec(std::initializer_list<double> genes, std::vector<std::uint32_t> legs = {}) {
  return jobs::TaskSpec{Direct(genes), std::move(legs), false};
}

TEST(PlanReuse, KnownResultsThenEarlierPositionsThenEvaluation) {
  const v1::Genome parent = Direct({1});
  v1::EvaluationResult parent_result;
  parent_result.set_x(11);
  const std::vector<jobs::TaskSpec> batch{Spec({2}), Spec({1}), Spec({2}), Spec({1}, {3}), Spec({3}), Spec({2})};
  const ReusePlan plan = PlanReuse(batch, {{&parent, {}, false, &parent_result}}, std::vector<bool>(6, false));
  EXPECT_FALSE(plan.known[0] || plan.copy_of[0]);
  ASSERT_TRUE(plan.known[1]);
  EXPECT_EQ(plan.known[1]->x(), 11);
  EXPECT_EQ(plan.copy_of[2], 0u);
  EXPECT_FALSE(plan.known[3] || plan.copy_of[3]) << "the parent was evaluated intact, this task without leg 3";
  EXPECT_FALSE(plan.known[4] || plan.copy_of[4]);
  EXPECT_EQ(plan.copy_of[5], 0u);
  EXPECT_EQ(plan.reused, 3u);
}

TEST(PlanReuse, AFailedEvaluationIsNotReused) {
  const v1::Genome parent = Direct({1});
  v1::EvaluationResult failed;
  failed.set_dead(true);
  failed.set_death_reason(v1::DEATH_REASON_EVALUATION_FAILED);
  const ReusePlan plan = PlanReuse({Spec({1})}, {{&parent, {}, false, &failed}}, {false});
  EXPECT_FALSE(plan.known[0]);
  EXPECT_EQ(plan.reused, 0u);
}

TEST(PlanReuse, ARestoredResultIsTheSourceOfLaterEqualPositions) {
  const ReusePlan plan = PlanReuse({Spec({5}), Spec({5}), Spec({5})}, {}, {true, false, false});
  EXPECT_FALSE(plan.copy_of[0]);
  EXPECT_EQ(plan.copy_of[1], 0u);
  EXPECT_EQ(plan.copy_of[2], 0u);
}

TEST(PlanReuse, CollidingHashesStillEvaluateDistinctTasks) {
  const ReusePlan plan = PlanReuse({Spec({1}), Spec({2}), Spec({1})}, {}, {false, false, false},
                                   [](std::string_view) { return std::uint64_t{42}; });
  EXPECT_FALSE(plan.copy_of[1]) << "a collision passed for a hit";
  EXPECT_EQ(plan.copy_of[2], 0u);
  EXPECT_GE(plan.collisions, 1u);
}

}  // namespace
}  // namespace evosig::scheduling
