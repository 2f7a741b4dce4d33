// evosig-checkpoint-bench: size and write time of a checkpoint at the paper's scale: 100 runs
// (5 encodings x 20 replicates), each with 100 parents (genome, result with its 2004-bit gait,
// objectives) and a pending batch of 100 children half evaluated. Prints size, encode time,
// durable write time (fsync + rename) and the fraction of run time at the default interval.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "common/genome/encoding.h"
#include "common/genome/random_genome.h"
#include "master/checkpoint/checkpoint_file.h"

int main() {
  using namespace evosig;
  using Clock = std::chrono::steady_clock;
  random::Rng rng(1);
  v1::Checkpoint checkpoint;
  checkpoint.set_format_version(checkpoint::kCheckpointFormatVersion);
  auto result = [&] {
    v1::EvaluationResult r;
    r.set_x(rng.Uniform(-1, 1));
    r.set_y(rng.Uniform(0, 3));
    r.set_forward_displacement(r.y());
    r.set_angle_degrees(rng.Uniform(-10, 10));
    r.set_physics_steps(380);
    r.set_contact_rows(334);
    r.set_contact_legs(6);
    std::string gait(251, '\0');
    for (auto& b : gait) b = static_cast<char>(rng.NextU64());
    r.set_contacts(gait);
    return r;
  };
  for (auto encoding : genome::AllEncodings())
    for (int replicate = 0; replicate < 20; ++replicate) {
      auto* job = checkpoint.add_jobs();
      job->set_encoding(encoding);
      job->set_replicate(replicate);
      auto* algorithm = job->mutable_evolution()->mutable_algorithm();
      algorithm->set_generation(4000);
      for (int i = 0; i < 100; ++i) {
        auto* parent = algorithm->add_parents();
        *parent->mutable_genome() = genome::RandomGenome(encoding, rng);
        *parent->mutable_outcome() = result();
        for (int k = 0; k < 3; ++k) parent->add_objectives(rng.Uniform(-30, 0));
        parent->set_crowding(rng.Uniform01());
        *algorithm->add_pending() = genome::RandomGenome(encoding, rng);
      }
      for (int i = 0; i < 4; ++i) algorithm->add_rng(rng.NextU64());
      for (int i = 0; i < 50; ++i) {
        auto* partial = job->add_partial();
        partial->set_position(i);
        *partial->mutable_result() = result();
      }
    }
  const auto dir = std::filesystem::temp_directory_path() / "evosig_checkpoint_bench";
  std::filesystem::remove_all(dir);
  const auto t0 = Clock::now();
  const std::string bytes = checkpoint::EncodeCheckpoint(checkpoint);
  const auto t1 = Clock::now();
  double write_seconds = 0;
  const int repeats = 5;
  for (int i = 0; i < repeats; ++i) {
    checkpoint.set_sequence(i);
    const auto w0 = Clock::now();
    checkpoint::WriteCheckpoint(dir, checkpoint, 3);
    write_seconds += std::chrono::duration<double>(Clock::now() - w0).count();
  }
  const auto r0 = Clock::now();
  const auto back = checkpoint::LoadNewestCheckpoint(dir);
  const auto r1 = Clock::now();
  const double encode = std::chrono::duration<double>(t1 - t0).count();
  const double write = write_seconds / repeats;
  std::printf("checkpoint at paper scale: %d runs x (100 parents + 100 pending + 50 partial results)\n",
              checkpoint.jobs_size());
  std::printf("size %.1f MiB | encode %.3f s | durable write (encode+fsync+rename) %.3f s | load+verify %.3f s\n",
              bytes.size() / 1048576.0, encode, write, std::chrono::duration<double>(r1 - r0).count());
  std::printf("at the default interval of 600 s: %.3f%% of run time\n", 100.0 * write / 600.0);
  std::filesystem::remove_all(dir);
  return back.jobs_size() == checkpoint.jobs_size() ? 0 : 1;
}
