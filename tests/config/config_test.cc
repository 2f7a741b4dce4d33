#include "master/config/config.h"

#include <gtest/gtest.h>

#include "master/accounting/planned_tasks.h"

namespace evosig::config {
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
  // The authors' behaviour is every preset's default (docs/fidelity.md).
  for (const auto& name : PresetNames()) {
    const auto c = Preset(name);
    EXPECT_EQ(c.simulation().servo_angle(), v1::SERVO_ANGLE_PREVIOUS_STEP) << name;
    EXPECT_EQ(c.simulation().contact_rows(), v1::CONTACT_ROWS_BEFORE_STEP) << name;
    EXPECT_TRUE(c.simulation().stop_at_death()) << name;
    EXPECT_EQ(c.simulation().flip_check_steps(), 25u) << name;
    EXPECT_EQ(c.simulation().cpg_timing(), v1::CPG_TIMING_ORIGINAL_CODE) << name;
    EXPECT_EQ(c.simulation().cpg_reset_order(), v1::CPG_RESET_AFTER_INTEGRATION) << name;
    EXPECT_EQ(c.simulation().settle_drift_check(), v1::SETTLE_DRIFT_AT_END) << name;
    EXPECT_TRUE(c.cppn_variation().add_connection_duplicates()) << name;
    EXPECT_EQ(c.direct_variation().sbx_equal_genes(), v1::SBX_EQUAL_GENES_HALF) << name;
    EXPECT_EQ(c.mutation_intensity().reading(), v1::INTENSITY_SCALES_STEP) << name;
    EXPECT_TRUE(c.cluster().reuse_evaluations()) << name;
  }
  // protocol §9: 5 x 20 x (8000 + 3 x 10000) x 100 ≈ 3.8e8 evaluations.
  EXPECT_NEAR(static_cast<double>(accounting::PlannedEvaluations(paper)), 3.8e8, 0.02e8);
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
  EXPECT_DOUBLE_EQ(c.simulation().slip(), 0.01);  // untouched protocol default
  ASSERT_EQ(c.recovery().scenarios_size(), 1);
  EXPECT_EQ(c.recovery().scenarios(0).removed_legs(0), 2u);
}

TEST(Config, ErrorsNameTheFieldAndWhatIsWrong) {
  EXPECT_NE(ErrorOf([] {
              ConfigFromText("evolution { population_size: 10 }", "f");
            }).find("'evolution.population_size' must be a positive multiple of 4"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              ConfigFromText("direct_variation { mutation_probability: 1.5 }", "f");
            }).find("'direct_variation.mutation_probability' must be a probability"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf([] { ConfigFromText("recovery { scenarios { removed_legs: 7 } }", "f"); }).find("recovery.scenarios[0]"),
      std::string::npos);
  EXPECT_NE(ErrorOf([] { ConfigFromText("simulation { control_step: -1 }", "f"); }).find("control_step"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ConfigFromText("encodings: ENCODING_ANN encodings: ENCODING_ANN", "f"); }).find("twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ConfigFromText("preset: \"huge\"", "f"); }).find("unknown preset 'huge'"), std::string::npos);
  const std::string parse =
      ErrorOf([] { ConfigFromText("replicates: 3\nevolution { generations: -4 }", "my.textproto"); });
  EXPECT_NE(parse.find("my.textproto"), std::string::npos) << parse;
  EXPECT_NE(parse.find("line 2"), std::string::npos) << parse;
  EXPECT_NE(ErrorOf([] { LoadConfigFile("/nonexistent/x.textproto"); }).find("cannot read the config"),
            std::string::npos);
  // The fidelity options: an explicit UNSPECIFIED names its field.
  EXPECT_NE(
      ErrorOf([] { ConfigFromText("simulation { servo_angle: SERVO_ANGLE_UNSPECIFIED }", "f"); }).find("servo_angle"),
      std::string::npos);
  EXPECT_NE(ErrorOf([] {
              ConfigFromText("mutation_intensity { reading: INTENSITY_READING_UNSPECIFIED }", "f");
            }).find("mutation_intensity.reading"),
            std::string::npos);
}

TEST(Config, EveryFidelityOptionHasItsAlternative) {
  const auto c = ConfigFromText(R"(simulation { servo_angle: SERVO_ANGLE_CURRENT contact_rows: CONTACT_ROWS_AFTER_STEP
  stop_at_death: false flip_check_steps: 0 cpg_timing: CPG_TIMING_SIMULATED
  cpg_reset_order: CPG_RESET_BEFORE_INTEGRATION settle_drift_check: SETTLE_DRIFT_EVERY_STEP }
cppn_variation { add_connection_duplicates: false }
direct_variation { sbx_equal_genes: SBX_EQUAL_GENES_INHERIT }
mutation_intensity { reading: INTENSITY_DIVIDES_ETA })",
                                "f");
  EXPECT_FALSE(c.simulation().stop_at_death());
  EXPECT_EQ(c.simulation().flip_check_steps(), 0u);
  const auto v = VariationSettings(c);
  EXPECT_FALSE(v.cppn.add_connection_duplicates);
  EXPECT_EQ(v.direct.equal_genes, moea::SbxEqualGenes::kInherit);
  EXPECT_EQ(v.direct.intensity_reading, moea::IntensityReading::kDividesEta);
  EXPECT_EQ(v.cppn.intensity_reading, moea::IntensityReading::kDividesEta);
  EXPECT_TRUE(VariationSettings(Preset("paper")).cppn.add_connection_duplicates);
  EXPECT_EQ(VariationSettings(Preset("paper")).direct.equal_genes, moea::SbxEqualGenes::kHalf);
  EXPECT_EQ(VariationSettings(ConfigFromText("direct_variation { sbx_equal_genes: SBX_EQUAL_GENES_ZERO }", "z"))
                .direct.equal_genes,
            moea::SbxEqualGenes::kZero);
}

}  // namespace
}  // namespace evosig::config
