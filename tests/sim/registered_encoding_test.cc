// A tiny encoding that lives in the tests only, to show that a new encoding is one controller plus
// one RegisterEncoding call (docs/architecture.md): "static-pose" queries a CPPN once per servo at
// (x, y, bias) and holds that pose. Validation, random genomes, mutation and evaluation take it as
// they take the five; the command line, replays, result tables and the report name it (the last tests).
#include <gtest/gtest.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <array>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "common/control/controller.h"
#include "common/control/cppn.h"
#include "common/eval/evaluate.h"
#include "common/genome/random_genome.h"
#include "common/genome/validate.h"
#include "common/sim/settings.h"
#include "master/analysis/result_schema.h"
#include "master/analysis/result_tables.h"
#include "master/hexapod/cppn_mutation.h"
#include "master/replay/replay_target.h"
#include "master/report/report_script.h"
#include "tests/support/run_command.h"
#include "tests/support/synthetic_run.h"
#include "worker/eval_command.h"

namespace evosig::sim {
namespace {

// An encoding number no built-in uses (proto3 enums carry unknown values).
constexpr auto kStaticPose = static_cast<v1::Encoding>(100);
constexpr std::array<v1::Activation, 2> kStaticPoseFunctions = {v1::ACTIVATION_SINE, v1::ACTIVATION_LINEAR};

// --- the controller file of the new encoding ---------------------------------------------------
class StaticPoseController : public control::Controller {
 public:
  StaticPoseController(const control::Cppn& cppn, const v1::SimulationSettings& s) {
    for (int leg = 0; leg < control::kLegs; ++leg)
      for (int joint = 0; joint < 2; ++joint) {
        const control::Point2 p = control::kServoPositions[leg][joint];
        const double in[3] = {p.x, p.y, 1.0};
        double out[1];
        cppn.Query(in, out);
        pose_[leg][joint] = std::clamp(out[0], -1.0, 1.0) * (joint == 0 ? s.s1_range() : s.s2_range());
      }
  }
  void Reset() override {}
  void Step(double, const control::FootContacts&, control::JointTargets& targets) override { targets = pose_; }

 private:
  control::JointTargets pose_{};
};

std::unique_ptr<control::Controller> DevelopStaticPose(const v1::Genome& genome, const v1::SimulationSettings& s) {
  return std::make_unique<StaticPoseController>(control::Cppn(genome.cppn()), s);
}

// --- the one registration line -------------------------------------------------------------------
const bool kRegistered =
    (control::RegisterEncoding({kStaticPose, "static-pose", true, 3, 1, kStaticPoseFunctions, "Static pose"},
                               &DevelopStaticPose),
     true);

TEST(RegisteredEncoding, IsKnownByNameAndTraits) {
  ASSERT_TRUE(kRegistered);
  EXPECT_EQ(genome::EncodingFromName("static-pose"), kStaticPose);
  EXPECT_EQ(genome::EncodingName(kStaticPose), "static-pose");
  EXPECT_EQ(genome::TraitsOf(kStaticPose).cppn_inputs, 3);
  EXPECT_EQ(genome::AllEncodings().size(), 5u);  // the paper's five stay the presets' encodings
  EXPECT_THROW(control::RegisterEncoding({kStaticPose, "another", true, 3, 1, kStaticPoseFunctions, "Another"},
                                         &DevelopStaticPose),
               std::invalid_argument);
  EXPECT_THROW(
      control::RegisterEncoding({static_cast<v1::Encoding>(101), "supg", true, 3, 1, kStaticPoseFunctions, "SUPG"},
                                &DevelopStaticPose),
      std::invalid_argument);
}

TEST(RegisteredEncoding, RandomGenomesValidateAndMutationsStayInItsFunctions) {
  random::Rng rng(3);
  v1::Genome genome = genome::RandomGenome(kStaticPose, rng);
  EXPECT_NO_THROW(genome::ValidateGenome(genome));
  int inputs = 0, outputs = 0;
  for (const auto& n : genome.cppn().neurons()) {
    inputs += n.role() == v1::NEURON_ROLE_INPUT;
    outputs += n.role() == v1::NEURON_ROLE_OUTPUT;
  }
  EXPECT_EQ(inputs, 3);
  EXPECT_EQ(outputs, 1);
  for (int i = 0; i < 300; ++i) {
    hexapod::MutateCppn(genome, hexapod::CppnMutationSettings{}, 4.0, rng);
    ASSERT_NO_THROW(genome::ValidateGenome(genome));
    for (const auto& n : genome.cppn().neurons())
      if (n.role() != v1::NEURON_ROLE_INPUT)
        ASSERT_TRUE(n.activation() == v1::ACTIVATION_SINE || n.activation() == v1::ACTIVATION_LINEAR);
  }
}

TEST(RegisteredEncoding, EvaluatesAndHoldsItsPose) {
  random::Rng rng(4);
  v1::EvaluationTask task;
  *task.mutable_genome() = genome::RandomGenome(kStaticPose, rng);
  *task.mutable_settings() = DefaultSimulationSettings();
  task.set_record_joint_targets(true);
  StartStateCache cache;
  const auto r = eval::Evaluate(task, cache);
  ASSERT_EQ(r.joint_targets_size(), 335 * 18);
  StaticPoseController expected(control::Cppn(task.genome().cppn()), task.settings());
  control::JointTargets pose{};
  expected.Step(0, {}, pose);
  for (int call = 0; call < 335; ++call)
    for (int leg = 0; leg < control::kLegs; ++leg) {
      ASSERT_EQ(r.joint_targets(call * 18 + 3 * leg), pose[leg][0]);
      ASSERT_EQ(r.joint_targets(call * 18 + 3 * leg + 1), pose[leg][1]);
    }
  // A held pose barely moves the robot.
  EXPECT_LT(std::hypot(r.x(), r.y()), 0.05);
}

// --- registered, it is everywhere an encoding is named: nothing else changes ----------------------
TEST(RegisteredEncoding, IsAChoiceOfTheEvalCommand) {
  CLI::App app;
  int exit_code = 0;
  worker::AddEvalCommand(app, exit_code);
  const std::string help = app.get_subcommand("eval")->help();
  EXPECT_NE(help.find("direct, cpg, cpg-fb, ann, supg or static-pose"), std::string::npos) << help;
  // Taken on the command line, and evaluated (the result goes to stdout).
  EXPECT_NO_THROW(app.parse("eval --encoding static-pose --random-genome --seed 5", false));
  EXPECT_EQ(exit_code, 0);
  CLI::App again;
  worker::AddEvalCommand(again, exit_code);
  EXPECT_THROW(again.parse("eval --encoding nonsense --random-genome", false), CLI::ValidationError);
}

TEST(RegisteredEncoding, IsAReplayTarget) {
  const replay::ReplayTarget target = replay::ParseReplayTarget("static-pose/3");
  EXPECT_EQ(target.encoding, kStaticPose);
  EXPECT_EQ(target.replicate, 3u);
  try {
    replay::ParseReplayTarget("nonsense/3");
    FAIL() << "an unknown encoding was taken";
  } catch (const replay::InvalidReplayTarget& e) {
    EXPECT_NE(std::string(e.what()).find("supg or static-pose"), std::string::npos) << e.what();
  }
}

TEST(RegisteredEncoding, ResultTablesAndTheReportOrderAndLabelItAfterThePapersFive) {
  using analysis::EncodingKey;
  EXPECT_LT(EncodingKey("direct"), EncodingKey("supg"));
  EXPECT_LT(EncodingKey("supg"), EncodingKey("static-pose"));
  EXPECT_LT(EncodingKey("static-pose"), EncodingKey("another-name"));
  // The report reads order and labels from results/schema.json, which the master writes from the
  // registry: the script itself, given the schema this process writes.
  const auto results = std::filesystem::path(::testing::TempDir()) / ("registered_" + std::to_string(getpid()));
  std::filesystem::create_directories(results);
  std::ofstream(results / "schema.json") << analysis::schema::SchemaJson();
  const std::string script =
      "import sys; sys.path.insert(0, '" EVOSIG_REPORT_DIR
      "'); import report_reading as m; "
      "m.load_schema('" +
      results.string() +
      "'); "
      "print('|'.join(m.ordered(['static-pose', 'zzz', 'supg', 'direct'])), m.label('static-pose'), m.label('cpg-fb'))";
  const auto out = testing::RunCommand("/usr/bin/python3 -c \"" + script + "\"");
  EXPECT_EQ(out.exit_code, 0) << out.output;
  EXPECT_EQ(out.output, "direct|supg|static-pose|zzz Static pose CPG-f/b\n");
  std::filesystem::remove_all(results);
}

TEST(RegisteredEncoding, AReportOfARunWithItShowsItsRowsLabelledAfterThePapersFive) {
  const analysis::TempDir dir;
  analysis::WriteSyntheticRun(
      dir.path(),
      {.replicates = 2, .generations = 3, .mutants = 4, .encodings = {"static-pose", "supg"}});  // written out of order
  ASSERT_EQ(report::RunReport(dir.path(), "/usr/bin/python3"), 0);  // the statistics, then make_report.py
  const std::string page = analysis::ReadText(dir.path() / "report" / "index.html");
  const auto headline = page.find("1. This run against the paper");
  ASSERT_NE(headline, std::string::npos);
  const auto supg = page.find(">SUPG<", headline), static_pose = page.find(">Static pose<", headline);
  ASSERT_NE(static_pose, std::string::npos) << "the headline table has no row for the registered encoding";
  EXPECT_LT(supg, static_pose) << "the registered encoding comes after the paper's five";
  EXPECT_EQ(page.find(">static-pose<"), std::string::npos) << "shown by its name, not its label";
}

}  // namespace
}  // namespace evosig::sim
