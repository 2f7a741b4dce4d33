// The signature job's mutants under signature.unchanged_mutants: KEEP is one call of the operator per
// mutant from the job's stream, clones included; REDRAW never gives the champion's genome, records its
// calls, and leaves every mutant KEEP changed (and the job stream) as it was.
#include "master/jobs/signature_job.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/genome/genome_identity.h"
#include "common/genome/random_genome.h"
#include "master/config/config.h"
#include "master/hexapod/unchanged_probability.h"

namespace evosig::jobs {
namespace {

std::shared_ptr<const config::ExperimentContext> Context(v1::UnchangedMutants mode, std::uint32_t mutants = 400) {
  v1::ExperimentConfig config = config::Preset("smoke");
  config.mutable_signature()->set_mutants(mutants);
  config.mutable_signature()->set_unchanged_mutants(mode);
  return std::make_shared<const config::ExperimentContext>(config, std::filesystem::temp_directory_path() / "unused");
}

// A CPPN champion small enough that many of its mutants are clones (about half at k = 0.25).
v1::Genome Champion() {
  random::Rng rng(21);
  return genome::RandomGenome(v1::ENCODING_SUPG, rng);
}

SignatureJob Job(v1::UnchangedMutants mode, std::uint32_t mutants = 400) {
  return SignatureJob(Context(mode, mutants), v1::ENCODING_SUPG, 0, Champion(), v1::EvaluationResult());
}

TEST(SignatureJob, KeepIsOneCallPerMutantFromTheJobStream) {
  const auto context = Context(v1::UNCHANGED_MUTANTS_KEEP);
  const SignatureJob job(context, v1::ENCODING_SUPG, 0, Champion(), v1::EvaluationResult());
  random::Rng rng(context->SeedFor(job.key()));
  const auto mutants = job.Mutants();
  ASSERT_EQ(mutants.size(), job.intensities().size());
  std::size_t clones = 0;
  for (std::size_t i = 0; i < mutants.size(); ++i) {
    v1::Genome expected = Champion();
    hexapod::MutateGenome(expected, context->variation, job.intensities()[i], rng);
    ASSERT_EQ(genome::GenomeIdentity(mutants[i]), genome::GenomeIdentity(expected)) << i;
    EXPECT_EQ(job.draws()[i], 1u);
    EXPECT_EQ(job.unchanged()[i], genome::SameGenome(expected, Champion()));
    clones += job.unchanged()[i];
  }
  EXPECT_GT(clones, mutants.size() / 10);  // a champion with clones, so REDRAW has work below
}

TEST(SignatureJob, RedrawNeverYieldsTheChampionAndKeepsEveryChangedMutant) {
  const SignatureJob keep = Job(v1::UNCHANGED_MUTANTS_KEEP), redraw = Job(v1::UNCHANGED_MUTANTS_REDRAW);
  const auto keep_mutants = keep.Mutants(), redraw_mutants = redraw.Mutants();
  ASSERT_EQ(keep_mutants.size(), redraw_mutants.size());
  const std::string champion = genome::GenomeIdentity(Champion());
  std::size_t redrawn = 0, calls = 0;
  for (std::size_t i = 0; i < redraw_mutants.size(); ++i) {
    EXPECT_NE(genome::GenomeIdentity(redraw_mutants[i]), champion) << i;
    EXPECT_FALSE(redraw.unchanged()[i]);
    calls += redraw.draws()[i];
    if (!keep.unchanged()[i]) {
      EXPECT_EQ(genome::GenomeIdentity(redraw_mutants[i]), genome::GenomeIdentity(keep_mutants[i])) << i;
      EXPECT_EQ(redraw.draws()[i], 1u);
    } else {
      EXPECT_GE(redraw.draws()[i], 2u);
      ++redrawn;
    }
  }
  EXPECT_GT(redrawn, 40u);
  EXPECT_GT(calls, redraw_mutants.size() + redrawn);  // some needed a third call or more
  // The same job made again (a resume, a replay) redraws the same mutants.
  const SignatureJob again = Job(v1::UNCHANGED_MUTANTS_REDRAW);
  const auto again_mutants = again.Mutants();
  ASSERT_EQ(again_mutants.size(), redraw_mutants.size());
  for (std::size_t i = 0; i < again_mutants.size(); ++i) {
    EXPECT_EQ(genome::GenomeIdentity(again_mutants[i]), genome::GenomeIdentity(redraw_mutants[i]));
    EXPECT_EQ(again.draws()[i], redraw.draws()[i]);
  }
}

TEST(SignatureJob, RedrawCallsFollowTheGeometricLawOfTheClosedForm) {
  // Mutant i needs its n-th call with P(unchanged)^(n-1) (1 - P(unchanged)): the mean number of calls
  // per mutant is 1 / (1 - P); checked over 400 mutants at k = 0.25 within 4 standard errors.
  const auto context = Context(v1::UNCHANGED_MUTANTS_REDRAW);
  const SignatureJob job(context, v1::ENCODING_SUPG, 0, Champion(), v1::EvaluationResult());
  const double p = hexapod::UnchangedProbability(Champion(), context->variation, 0.25);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < job.intensities().size(); ++i)
    if (job.intensities()[i] == 0.25) sum += job.draws()[i], ++n;
  ASSERT_EQ(n, 400u);
  const double mean = 1 / (1 - p), sd = std::sqrt(p) / (1 - p);
  EXPECT_NEAR(sum / n, mean, 4 * sd / std::sqrt(static_cast<double>(n))) << "P(unchanged) = " << p;
}

// The job keeps no genomes: every Batch() (a resume's too) makes the same mutants again, and a job
// restored finished makes none (its rows are written), yet counts its evaluations.
TEST(SignatureJob, BatchMakesTheSameMutantsAgainAndAJobRestoredFinishedMakesNone) {
  for (auto mode : {v1::UNCHANGED_MUTANTS_KEEP, v1::UNCHANGED_MUTANTS_REDRAW}) {
    SignatureJob job = Job(mode, 50);
    const auto mutants = job.Mutants();
    ASSERT_EQ(mutants.size(), 150u);  // 3 intensities in the smoke preset
    const auto batch = job.Batch(), again = job.Batch();
    ASSERT_EQ(batch.size(), mutants.size());
    ASSERT_EQ(again.size(), mutants.size());
    for (std::size_t i = 0; i < mutants.size(); ++i) {
      EXPECT_EQ(genome::GenomeIdentity(batch[i].genome), genome::GenomeIdentity(mutants[i])) << i;
      EXPECT_EQ(genome::GenomeIdentity(again[i].genome), genome::GenomeIdentity(mutants[i])) << i;
      EXPECT_TRUE(batch[i].removed_legs.empty());
    }
    EXPECT_EQ(job.evaluations_done(), 0u);
    const SignatureJob done(Context(mode, 50), v1::ENCODING_SUPG, 0, Champion(), v1::EvaluationResult(), true);
    EXPECT_TRUE(done.Finished());
    EXPECT_TRUE(done.intensities().empty());
    EXPECT_EQ(done.evaluations_done(), 150u);
  }
}

TEST(SignatureJob, RedrawWithAnOperatorThatNeverChangesAnythingIsAClearError) {
  v1::ExperimentConfig config = config::Preset("smoke");
  config.mutable_signature()->set_unchanged_mutants(v1::UNCHANGED_MUTANTS_REDRAW);
  auto context = std::make_shared<config::ExperimentContext>(config, std::filesystem::temp_directory_path() / "unused");
  auto& cppn = context->variation.cppn;
  cppn.weight_probability = cppn.activation_probability = cppn.add_connection_probability =
      cppn.delete_connection_probability = cppn.add_neuron_probability = cppn.delete_neuron_probability = 0;
  try {
    SignatureJob(context, v1::ENCODING_SUPG, 0, Champion(), v1::EvaluationResult());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("REDRAW: 1000000 calls of the mutation operator"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace evosig::jobs
