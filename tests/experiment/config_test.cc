#include "experiment/config.h"

#include <gtest/gtest.h>

#include "experiment/results_merge.h"

namespace evosig {
namespace {

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InvalidConfig& e) {
    return e.what();
  }
  return "";
}

TEST(Config, EveryPresetIsValidAndThePaperPresetHasTheSpecNumbers) {
  for (const auto& name : PresetNames()) EXPECT_NO_THROW(ValidateConfig(Preset(name))) << name;
  const auto paper = Preset("paper");
  EXPECT_EQ(paper.replicates(), 20u);
  EXPECT_EQ(paper.evolution().population_size(), 100u);
  EXPECT_EQ(paper.evolution().generations(), 8000u);
  EXPECT_EQ(paper.signature().mutants(), 1000u);
  EXPECT_EQ(paper.recovery().generations(), 10000u);
  EXPECT_EQ(paper.recovery().scenarios_size(), 3);
  EXPECT_DOUBLE_EQ(paper.simulation().friction_mu(), 0.8);
  // SPEC §9: 5 x 20 x (8000 + 3 x 10000) x 100 ≈ 3.8e8 evaluations.
  EXPECT_NEAR(static_cast<double>(PlannedEvaluations(paper)), 3.8e8, 0.02e8);
}

TEST(Config, TextOverridesThePresetAndRepeatedFieldsReplace) {
  const auto c = ConfigFromText(R"(preset: "demo"
encodings: ENCODING_SUPG
replicates: 3
simulation { friction_mu: 0.9 }
recovery { scenarios { removed_legs: 2 } })",
                                "test");
  EXPECT_EQ(c.preset(), "demo");
  ASSERT_EQ(c.encodings_size(), 1);
  EXPECT_EQ(c.encodings(0), v1::ENCODING_SUPG);
  EXPECT_EQ(c.replicates(), 3u);
  EXPECT_EQ(c.evolution().population_size(), 16u);  // from the demo preset
  EXPECT_DOUBLE_EQ(c.simulation().friction_mu(), 0.9);
  EXPECT_DOUBLE_EQ(c.simulation().slip(), 0.01);  // untouched SPEC default
  ASSERT_EQ(c.recovery().scenarios_size(), 1);
  EXPECT_EQ(c.recovery().scenarios(0).removed_legs(0), 2u);
}

TEST(Config, ErrorsNameTheFieldAndWhatIsWrong) {
  EXPECT_NE(ErrorOf([] { ConfigFromText("evolution { population_size: 10 }", "f"); })
                .find("'evolution.population_size' must be a positive multiple of 4"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ConfigFromText("direct_variation { mutation_probability: 1.5 }", "f"); })
                .find("'direct_variation.mutation_probability' must be a probability"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ConfigFromText("recovery { scenarios { removed_legs: 7 } }", "f"); }).find("recovery.scenarios[0]"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ConfigFromText("simulation { control_step: -1 }", "f"); }).find("control_step"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ConfigFromText("encodings: ENCODING_ANN encodings: ENCODING_ANN", "f"); }).find("twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ConfigFromText("preset: \"huge\"", "f"); }).find("unknown preset 'huge'"), std::string::npos);
  const std::string parse = ErrorOf([] { ConfigFromText("replicates: 3\nevolution { generations: -4 }", "my.textproto"); });
  EXPECT_NE(parse.find("my.textproto"), std::string::npos) << parse;
  EXPECT_NE(parse.find("line 2"), std::string::npos) << parse;
  EXPECT_NE(ErrorOf([] { LoadConfigFile("/nonexistent/x.textproto"); }).find("cannot read the config"), std::string::npos);
}

}  // namespace
}  // namespace evosig
